# Shared by the install, package and cluster tests (sourced). Each test prints what it checks, fails with a
# message naming what went wrong, and exits 77 (ctest: skipped) when this machine cannot run it, saying why.

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*" >&2; exit 77; }
step() { echo "== $*"; }

# A scratch folder removed on exit (after the test's own clean-up, which it adds with `on_exit`).
scratch=$(mktemp -d "${TMPDIR:-/tmp}/eurosim-test.XXXXXX")
exit_hooks=()
on_exit() { exit_hooks+=("$1"); }
run_exit_hooks() {
  local i
  for ((i = ${#exit_hooks[@]} - 1; i >= 0; i--)); do eval "${exit_hooks[$i]}" || true; done
  rm -rf "$scratch"
}
trap run_exit_hooks EXIT

# hidden DIR... -- CMD...: runs the program CMD in a private mount namespace in which every DIR is an empty
# tmpfs, so that nothing under them — the clone, its build tree — can be read: for the program inside, the
# clone is gone. Give nested folders innermost first. Needs root (unshare --mount); `need_hiding` skips the
# test otherwise.
hidden() {
  local dirs=()
  while [ "$1" != "--" ]; do dirs+=("$1"); shift; done
  shift
  unshare --mount --propagation private bash -c '
    n=$1; shift
    for ((i = 0; i < n; i++)); do mount -t tmpfs -o size=1m,mode=0755 eurosim-hidden "$1" || exit 99; shift; done
    exec "$@"' hide "${#dirs[@]}" "${dirs[@]}" "$@"
}
need_hiding() {
  [ "$(id -u)" -eq 0 ] || skip "hiding the source tree needs root (a private mount namespace); run as root"
  unshare --mount --propagation private true 2>/dev/null || skip "unshare --mount is not permitted here"
}

# A clean environment for the program under test, as a command prefix: no build or source path in it, no
# EUROSIM_* variable, a fresh HOME (settings), the display of the test run if it has one.
mkdir -p "$scratch/home"
clean_env=(env -i PATH=/usr/local/bin:/usr/bin:/bin HOME="$scratch/home" LANG=C.UTF-8)
if [ -n "${DISPLAY:-}" ]; then clean_env+=(DISPLAY="$DISPLAY"); fi
if [ -n "${XAUTHORITY:-}" ]; then clean_env+=(XAUTHORITY="$XAUTHORITY"); fi
