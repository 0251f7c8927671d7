#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR — the installed package works without the sources.
#
# 1. `cmake --install` into a temporary prefix; the layout docs/install.md promises is there.
# 2. With the sources and the build tree hidden (an empty tmpfs mounted over them in a mount
#    namespace of this test's own, with a network namespace that has only loopback), the
#    prefix's imp_reproduce prints exactly what the build tree's prints, and the prefix's
#    imp_run runs the paper's PD experiment over DDS with the same ‖ξ‖L2 to the last digit.
# 3. A downstream CMake project (tests/install/downstream) finds the package, builds against
#    Imp::core and Imp::contract and computes one control cycle, sources hidden.
# 4. `cpack -G DEB`: the package depends on Debian packages only, installs with dpkg into an
#    empty root, and its imp_reproduce run from there matches too.
set -euo pipefail
build="$(realpath "$1")"
src="$(realpath "$2")"
work="$(mktemp -d "${TMPDIR:-/tmp}/imp_install_test.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() {
  echo "install_test: FAIL: $*"
  exit 1
}
case "$work/" in "$src/"* | "$build/"*) fail "temporary folder $work is inside the sources or the build" ;; esac
[ "$(id -u)" -eq 0 ] || fail "needs root (mount and network namespaces hide the sources)"

# hidden CMD...: CMD with the sources and the build tree replaced by empty folders, loopback only.
hidden() {
  unshare --mount --net -- bash -c '
    ip link set lo up
    for d in "$1" "$0"; do mount -t tmpfs -o size=1m imp_hidden "$d"; done  # build first: it may lie inside
    shift
    exec "$@"' "$src" "$build" "$@"
}

# 1. Install.
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in bin/imp_run bin/imp_reproduce bin/imp_plant bin/imp_joint_io bin/imp_force_sensor \
  bin/imp_impedance_controller bin/imp_trajectory_generator bin/imp_record bin/imp_report \
  bin/imp_deploy share/impedance_dds/deploy/config/paper_experiment.yaml \
  share/impedance_dds/deploy/config/qos.yaml share/impedance_dds/sim/profiles/rig.yaml \
  share/impedance_dds/deploy/deployments/one_host.yaml share/impedance_dds/idl/impedance.idl \
  share/impedance_dds/idl/contract.yaml share/impedance_dds/tools/report/plot_report.py \
  share/impedance_dds/deploy/imp_deploy include/imp/arm_model.h include/imp/contract/messages.h \
  lib/cmake/ImpedanceDds/ImpedanceDdsConfig.cmake lib/libimp_core.a; do
  [ -e "$prefix/$f" ] || fail "cmake --install did not install $f"
done
programs="$(ls "$prefix/bin")"
if grep -q "_test\|bench\|fuzz" <<<"$programs"; then fail "a test program was installed: $programs"; fi

# 2. The prefix's programs with the sources hidden.
"$build/bin/imp_reproduce" --law all --json >"$work/reference.txt"
hidden "$prefix/bin/imp_reproduce" --law all --json >"$work/installed.txt" 2>&1 ||
  fail "the installed imp_reproduce failed with the sources hidden: $(cat "$work/installed.txt")"
diff "$work/reference.txt" "$work/installed.txt" >/dev/null ||
  fail "the installed imp_reproduce prints other numbers: $(diff "$work/reference.txt" "$work/installed.txt" | head -5)"
hidden "$prefix/bin/imp_run" --help >"$work/help.txt"
if grep -q "$src" "$work/help.txt"; then fail "imp_run --help names the source tree: $(grep "$src" "$work/help.txt")"; fi
grep -q "$prefix/share/impedance_dds/deploy/config/paper_experiment.yaml" "$work/help.txt" ||
  fail "imp_run's default configuration is not the prefix's"

mkdir "$work/logs"
hidden "$prefix/bin/imp_run" --law pd --json --logs "$work/logs" >"$work/run.txt" 2>&1 ||
  fail "the installed imp_run failed with the sources hidden: $(tail -5 "$work/run.txt")"
xi_of() { grep -o '"xi_L2_m":[^,}]*' "$1" | head -1; }
want="$(grep '"law":"pd"' "$work/reference.txt" | grep -o '"xi_L2_m":[^,}]*' | head -1)"
got="$(xi_of "$work/run.txt")"
[ -n "$want" ] && [ "$want" = "$got" ] ||
  fail "the installed system's PD run gives $got, the in-process reproduction $want"

# 3. A downstream project against the installed package.
cp -r "$src/tests/install/downstream" "$work/downstream"
hidden bash -c "cmake -S '$work/downstream' -B '$work/downstream-build' -G Ninja \
  -DCMAKE_PREFIX_PATH='$prefix' >'$work/downstream.log' 2>&1 &&
  cmake --build '$work/downstream-build' >>'$work/downstream.log' 2>&1" ||
  fail "the downstream project does not build: $(tail -15 "$work/downstream.log")"
hidden "$work/downstream-build/one_cycle" >"$work/one_cycle.txt" ||
  fail "the downstream control cycle is wrong: $(cat "$work/one_cycle.txt")"

# 4. The Debian package.
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/package" >"$work/cpack.log" 2>&1) ||
  fail "cpack failed: $(tail -15 "$work/cpack.log")"
deb="$(ls "$work"/package/*.deb)"
depends="$(dpkg-deb -f "$deb" Depends)"
for d in libfastrtps2.9 libddsc0debian libyaml-cpp0.7 python3; do
  grep -q "$d" <<<"$depends" || fail "the package does not depend on $d: $depends"
done
contents="$(dpkg-deb -c "$deb")"
grep -q "\./usr/bin/imp_run$" <<<"$contents" || fail "the package has no /usr/bin/imp_run"
root="$work/root"
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates"
touch "$root/var/lib/dpkg/status" "$root/var/lib/dpkg/available"
dpkg --root="$root" --force-depends --force-script-chrootless -i "$deb" >"$work/dpkg.log" 2>&1 ||
  fail "dpkg -i into an empty root failed: $(tail -5 "$work/dpkg.log")"
dpkg --root="$root" -s impedance-dds | grep -q "install ok installed" ||
  fail "dpkg does not list impedance-dds as installed in the empty root"
hidden "$root/usr/bin/imp_reproduce" --law all --json >"$work/packaged.txt" 2>&1 ||
  fail "the packaged imp_reproduce failed: $(cat "$work/packaged.txt")"
diff "$work/reference.txt" "$work/packaged.txt" >/dev/null || fail "the packaged imp_reproduce prints other numbers"
apt-get install --simulate --no-install-recommends "$deb" >"$work/apt.log" 2>&1 ||
  fail "apt cannot satisfy the package's dependencies: $(tail -5 "$work/apt.log")"

echo "install_test: installed, packaged ($(du -k "$deb" | cut -f1) KiB .deb), same numbers with the sources hidden"
