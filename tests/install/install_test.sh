#!/usr/bin/env bash
# From a clone to an install that no longer needs the clone. The suite's own build (in CI: a fresh clone's
# fresh build) is installed with `cmake --install` into a temporary prefix P; then, with the clone and its
# build tree hidden (an empty tmpfs over each, in a private mount namespace: for the program, the clone is
# deleted) and a clean environment, P/bin/eurosim must work with its defaults:
#   doctor, sim, gui --screenshot (on the test run's display, or xvfb-run), experiment run edge-cases --fast,
# and give the same screenshot and report bytes as the build tree's program. Also: the installed files are
# the ones listed in cmake/EuroSimInstall.cmake and come from tracked files only; the installed binary holds
# neither tree's path; a copy of the binary without a data folder beside it says where it looked and works
# once $EUROSIM_DATA_DIR names the installed data.
# Usage: install_test.sh SOURCE_DIR BUILD_DIR GUI(ON|OFF)
set -euo pipefail
src=$(realpath "$1") build=$(realpath "$2") gui=$3
. "$(dirname "$0")/common.sh"
need_hiding
P=$scratch/prefix
hide=("$build" "$src")
[[ "$build" == "$src"/* ]] || hide=("$src" "$build")

step "cmake --install $build --prefix P"
cmake --install "$build" --prefix "$P" >"$scratch/install.log" || { cat "$scratch/install.log"; fail "cmake --install"; }
for f in bin/eurosim share/eurosim/maps/eurobot2015.json share/eurosim/maps/thesis/medium_1.json \
         share/eurosim/maps/thesis/edge_a.json share/eurosim/policies/default.json \
         share/eurosim/assets/theme/board.json share/eurosim/assets/icon/eurosim.svg share/eurosim/assets/README.md \
         share/applications/eurosim.desktop share/icons/hicolor/scalable/apps/eurosim.svg \
         share/icons/hicolor/48x48/apps/eurosim.png share/icons/hicolor/256x256/apps/eurosim.png \
         share/man/man1/eurosim.1.gz share/doc/eurosim/README.md share/doc/eurosim/docs/map-format.md \
         share/doc/eurosim/docs/experiments/README.md; do
  [ -f "$P/$f" ] || fail "not installed: $f"
done
echo "the listed files are installed ($(find "$P" -type f | wc -l) files)"

step "every installed data file is a tracked file of the clone (a fresh clone installs the same)"
if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  untracked=0
  while IFS= read -r f; do
    rel=${f#"$P/share/eurosim/"}
    case $rel in policies/*) rel=assets/$rel ;; esac
    git -C "$src" ls-files --error-unmatch "$rel" >/dev/null 2>&1 || { echo "  not tracked: $rel"; untracked=1; }
  done < <(find "$P/share/eurosim" -type f)
  [ $untracked -eq 0 ] || fail "installed files that a fresh clone does not have"
  echo "all $(find "$P/share/eurosim" -type f | wc -l) data files are tracked"
else
  echo "(not a git checkout: skipped)"
fi

step "the installed binary holds no path of the source or the build tree"
for tree in "$src" "$build"; do
  if grep -a -o -F "$tree" "$P/bin/eurosim" | head -3 | grep -q .; then fail "$P/bin/eurosim contains $tree"; fi
done
echo "no '$src' and no '$build' in $(stat -c %s "$P/bin/eurosim") bytes"
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$P/share/applications/eurosim.desktop" || fail "the desktop entry is not valid"
  echo "the desktop entry is valid (desktop-file-validate)"
fi

step "the build tree's program, for reference"
mkdir -p "$scratch/ref"
(cd "$scratch/ref" && "${clean_env[@]}" "$build/app/eurosim" experiment run edge-cases --fast >/dev/null 2>&1) ||
  fail "the build tree's experiment run failed"
run_gui() {  # PROGRAM PNG [wrapper...]: a screenshot with every default (map, policy, theme), after
  local program=$1 png=$2  # $script when set
  shift 2
  local args=(gui --screenshot "$png")
  if [ -n "${script:-}" ]; then args+=(--script "$script"); fi
  if [ -n "${DISPLAY:-}" ]; then "$@" "$program" "${args[@]}"
  else "$@" xvfb-run -a "$program" "${args[@]}"; fi
}
# The match at 20 s with the Live tab open: the board as the default map, policy and theme make it, and no
# path on screen (the Match tab shows the policy's path, which differs between the two).
printf 'play 20\npanel live\n' >"$scratch/match.script"
if [ "$gui" = ON ]; then
  (cd "$scratch/ref" && script=$scratch/match.script run_gui "$build/app/eurosim" "$scratch/ref/match.png" "${clean_env[@]}" >/dev/null) ||
    fail "the build tree's screenshot failed"
fi

step "with the clone hidden: P/bin/eurosim with its defaults"
mkdir -p "$scratch/run"
cd "$scratch/run"
inside() { hidden "${hide[@]}" -- "${clean_env[@]}" "$@"; }
if inside ls -A "$src" "$build" 2>/dev/null | grep -q .; then fail "the clone is still visible inside the namespace"; fi
inside "$P/bin/eurosim" doctor >doctor.txt || { cat doctor.txt; fail "eurosim doctor: exit $?"; }
grep -q "$P/share/eurosim" doctor.txt && grep -q "found: in use" doctor.txt && grep -q "everything found" doctor.txt ||
  { cat doctor.txt; fail "doctor does not report the installed data folder"; }
echo "doctor: data in $P/share/eurosim, everything found"
inside "$P/bin/eurosim" sim >sim.txt 2>&1 || { cat sim.txt; fail "eurosim sim"; }
grep -q "total" sim.txt || { cat sim.txt; fail "eurosim sim printed no score"; }
echo "sim: $(grep -m1 total sim.txt | tr -s ' ')"
if [ "$gui" = ON ]; then
  run_gui "$P/bin/eurosim" "$scratch/run/shot.png" hidden "${hide[@]}" -- "${clean_env[@]}" >gui.txt 2>&1 ||
    { cat gui.txt; fail "eurosim gui --screenshot"; }
  [ "$(head -c 8 shot.png | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] || fail "gui --screenshot wrote no PNG"
  [ "$(od -An -j16 -N8 -tx1 shot.png | tr -d ' ')" = 0000050000000320 ] || fail "the screenshot is not 1280x800"
  echo "gui --screenshot: a 1280x800 PNG of $(stat -c %s shot.png) bytes"
  script=$scratch/match.script run_gui "$P/bin/eurosim" "$scratch/run/match.png" hidden "${hide[@]}" -- \
    "${clean_env[@]}" >gui.txt 2>&1 || { cat gui.txt; fail "eurosim gui --script --screenshot"; }
  cmp "$scratch/run/match.png" "$scratch/ref/match.png" || fail "the installed program's match at 20 s looks different"
  echo "gui --script (play 20): the same PNG as the build tree's program"
else
  echo "gui: not in this build (EUROSIM_GUI=OFF)"
fi
inside "$P/bin/eurosim" experiment run edge-cases --fast >exp.txt 2>&1 || { cat exp.txt; fail "experiment run edge-cases --fast"; }
for f in report.md results.csv; do
  cmp "experiments/edge-cases/$f" "$scratch/ref/experiments/edge-cases/$f" || fail "$f differs from the build tree's"
done
echo "experiment run edge-cases --fast: report.md and results.csv as the build tree's, $(ls experiments/edge-cases/*.png | wc -l) figures"

step "a copy of the binary alone: says where it looked; works with \$EUROSIM_DATA_DIR"
mkdir -p "$scratch/alone/bin"
cp "$P/bin/eurosim" "$scratch/alone/bin/"
set +e
inside "$scratch/alone/bin/eurosim" doctor >alone.txt; rc=$?
set -e
[ $rc -eq 1 ] && grep -q "no data folder found" alone.txt && grep -q "$scratch/alone/share/eurosim" alone.txt ||
  { cat alone.txt; fail "without data the doctor must exit 1 and name the folders it tried (exit $rc)"; }
set +e
inside "$scratch/alone/bin/eurosim" sim >alone-sim.txt 2>&1; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "$scratch/alone/share/eurosim/maps/eurobot2015.json" alone-sim.txt ||
  { cat alone-sim.txt; fail "without data sim must exit 2 naming the map it looked for (exit $rc)"; }
echo "alone: doctor exit 1, sim exit 2: $(head -1 alone-sim.txt)"
hidden "${hide[@]}" -- "${clean_env[@]}" EUROSIM_DATA_DIR="$P/share/eurosim" "$scratch/alone/bin/eurosim" doctor >env.txt ||
  { cat env.txt; fail "doctor with EUROSIM_DATA_DIR"; }
grep -A1 'EUROSIM_DATA_DIR   '"$P/share/eurosim" env.txt | grep -q "found: in use" || { cat env.txt; fail "EUROSIM_DATA_DIR not in use"; }
hidden "${hide[@]}" -- "${clean_env[@]}" EUROSIM_DATA_DIR="$P/share/eurosim" "$scratch/alone/bin/eurosim" sim >/dev/null ||
  fail "sim with EUROSIM_DATA_DIR"
echo "alone with EUROSIM_DATA_DIR=P/share/eurosim: doctor and sim work"
echo "install test passed"
