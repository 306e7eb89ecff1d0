#!/usr/bin/env bash
# The Debian package: CPack's DEB generator on the suite's build (what scripts/package.sh runs after building),
# then its control fields (dependencies from dpkg-shlibdeps, plus the font), its contents, an install into a
# scratch root with `dpkg --root` and, with the clone hidden, `eurosim map check` and `eurosim doctor` from the
# installed tree; finally `dpkg --root -r` removes every file it installed.
# Usage: deb_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$(realpath "$1") build=$(realpath "$2")
. "$(dirname "$0")/common.sh"
command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null || skip "needs dpkg-deb and dpkg-shlibdeps (dpkg-dev)"
need_hiding
hide=("$build" "$src")
[[ "$build" == "$src"/* ]] || hide=("$src" "$build")

step "cpack -G DEB (the deb preset's generator) on $build"
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/pkg" >"$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log"; fail "cpack"; }
deb=$(ls "$scratch"/pkg/eurosim_*.deb)
echo "built $(basename "$deb"), $(stat -c %s "$deb") bytes"

step "control fields"
dpkg-deb --field "$deb" Package Version Architecture Section Depends | tee "$scratch/fields.txt"
depends=$(dpkg-deb --field "$deb" Depends)
# What the binary links (dpkg-shlibdeps) and the font the plots need.
for dep in libc6 libstdc++6 libgcc-s1 libsdl2-2.0-0 libzmq5 libfontconfig1 libstb0 fonts-dejavu-core; do
  tr ',' '\n' <<<"$depends" | sed 's/^ *//; s/ .*//' | grep -qxF "$dep" || fail "Depends lacks $dep: $depends"
done
[ "$(dpkg-deb --field "$deb" Package)" = eurosim ] || fail "the package is not called eurosim"

step "contents"
dpkg-deb --contents "$deb" | awk '{print $6}' >"$scratch/contents.txt"
for f in ./usr/bin/eurosim ./usr/share/eurosim/maps/eurobot2015.json ./usr/share/eurosim/maps/thesis/medium_1.json \
         ./usr/share/eurosim/policies/default.json ./usr/share/eurosim/assets/theme/board.json \
         ./usr/share/eurosim/assets/icon/eurosim.svg ./usr/share/applications/eurosim.desktop \
         ./usr/share/icons/hicolor/scalable/apps/eurosim.svg ./usr/share/icons/hicolor/48x48/apps/eurosim.png \
         ./usr/share/icons/hicolor/256x256/apps/eurosim.png ./usr/share/man/man1/eurosim.1.gz ./usr/share/doc/eurosim/README.md \
         ./usr/share/doc/eurosim/docs/experiments/README.md; do
  grep -qxF "$f" "$scratch/contents.txt" || fail "the package lacks $f"
done
if grep -v '^\./usr/' "$scratch/contents.txt" | grep -v '^\./$' | grep -q .; then
  fail "files outside /usr: $(grep -v '^\./usr/' "$scratch/contents.txt" | grep -v '^\./$' | head -3)"
fi
echo "$(grep -vc '/$' "$scratch/contents.txt") files, all under /usr, the listed ones among them"

step "dpkg --root R -i (a scratch root)"
R=$scratch/root
mkdir -p "$R/var/lib/dpkg/info" "$R/var/lib/dpkg/updates" "$R/var/lib/dpkg/triggers"
touch "$R/var/lib/dpkg/status"
# --force-depends: the scratch root has none of the dependencies; they are the machine's own here.
dpkg --root="$R" --force-depends --log=/dev/null -i "$deb" >"$scratch/dpkg.log" 2>&1 || { cat "$scratch/dpkg.log"; fail "dpkg -i"; }
dpkg --root="$R" -s eurosim | grep -q "Status: install ok installed" || fail "dpkg does not list eurosim as installed"
echo "installed: $(dpkg --root="$R" -L eurosim | wc -l) paths"

step "with the clone hidden: eurosim map check and doctor from the installed tree"
inside() { hidden "${hide[@]}" -- "${clean_env[@]}" "$@"; }
cd "$scratch"
inside "$R/usr/bin/eurosim" map check "$R"/usr/share/eurosim/maps/eurobot2015.json "$R"/usr/share/eurosim/maps/thesis/*.json \
  >check.txt 2>&1 || { cat check.txt; fail "eurosim map check of the installed maps"; }
echo "map check: $(ls "$R"/usr/share/eurosim/maps/thesis/*.json | wc -l) experiment maps and the field are valid"
set +e
inside "$R/usr/bin/eurosim" map check "$src/tests/data/bad_maps/negative_x.json" >bad.txt 2>&1; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "negative_x.json: cannot open" bad.txt || { cat bad.txt; fail "a hidden file must be unreadable (exit $rc)"; }
echo "a map of the hidden clone cannot be read: exit 2"
inside "$R/usr/bin/eurosim" doctor >doctor.txt || { cat doctor.txt; fail "eurosim doctor in the scratch root"; }
grep -q "$R/usr/share/eurosim" doctor.txt && grep -q "everything found" doctor.txt || { cat doctor.txt; fail "doctor"; }
echo "doctor: data in $R/usr/share/eurosim, everything found"
inside "$R/usr/bin/eurosim" sim --runs 3 >sim.txt || { cat sim.txt; fail "eurosim sim from the scratch root"; }
echo "sim --runs 3 from the installed tree: ok"

step "dpkg --root R -r"
dpkg --root="$R" --log=/dev/null -r eurosim >"$scratch/dpkg-r.log" 2>&1 || { cat "$scratch/dpkg-r.log"; fail "dpkg -r"; }
left=0
if [ -d "$R/usr" ]; then left=$(find "$R/usr" -type f | wc -l); fi
[ "$left" -eq 0 ] || fail "$left files left under $R/usr after dpkg -r"
echo "removed: no file left"
echo "package test passed"
