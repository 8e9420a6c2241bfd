#!/usr/bin/env bash
# The installed package end to end: `cmake --install` of this build into a staging prefix, which
# is then moved (the package must be relocatable); examples/cmake_project is configured against it
# with find_package(gc2cl), built (gc2cl_translate runs the installed gc2cl at build time), edited
# and rebuilt (re-translation), and run on OpenCL from another directory.
#   cmake_package.sh BUILD_DIR WORK EXAMPLE_SOURCE_DIR
# Exit 77 (skipped) when this build has no install rules or no gc2cl yet, or no OpenCL device.
set -euo pipefail
build=$1 work=$2 example=$3
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

grep -q "gc2clConfig.cmake" "$build/cmake_install.cmake" 2>/dev/null ||
  skip "no install rules (the top-level CMakeLists.txt must include(Install))"
[ -x "$build/engine/gc2cl" ] || skip "gc2cl is not built in $build"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/stage" >"$work/install.log"
mv "$work/stage" "$work/prefix"
prefix=$work/prefix
for f in bin/gc2cl include/gc2cl/opencl_helper.h include/gc2cl/MWCudaDimUtility.hpp \
         share/gc2cl/device/gc2cl_device.h share/gc2cl/rulesets/gpucoder/ruleset.yaml \
         lib/cmake/gc2cl/gc2clConfig.cmake lib/cmake/gc2cl/gc2clConfigVersion.cmake \
         lib/cmake/gc2cl/gc2clTargets.cmake lib/cmake/gc2cl/gc2clTranslate.cmake; do
  [ -e "$prefix/$f" ] || fail "installed tree lacks $f"
done
ls "$prefix"/lib*/libgc2cl_runtime.a >/dev/null 2>&1 || fail "installed tree lacks libgc2cl_runtime.a"
if grep -rq "$(cd "$build" && pwd)\|/helper_runtime/include" "$prefix"/lib*/cmake/gc2cl/gc2clTargets*.cmake; then
  fail "exported targets name build or source folders"
fi
# The installed binary uses the installed rulesets (share/gc2cl/rulesets beside bin/): all there.
"$prefix/bin/gc2cl" rules list >"$work/rules-list.txt" || fail "installed gc2cl cannot list its rules"
"$prefix/bin/gc2cl" rules test >"$work/rules-test.log" 2>&1 ||
  { cat "$work/rules-test.log"; fail "the installed rulesets' examples fail"; }

cp -r "$example" "$work/src"
rm -rf "$work/src/build"
cmake -S "$work/src" -B "$work/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" || { cat "$work/configure.log"; fail "configure"; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build"; }
grep -q "gc2cl: translating" "$work/build.log" || fail "the build did not run gc2cl"
grep -q "gc2cl::launch" "$work/build/scale.gc2cl/scale.cpp" || fail "scale.cpp has no gc2cl::launch"
[ -f "$work/build/scale.kernels/scale.cl" ] || fail "kernel folder lacks scale.cl"
[ -f "$work/build/scale.cl" ] && [ -f "$work/build/gc2cl_device.h" ] ||
  fail "gc2cl_copy_kernels did not put the kernels beside scale_demo"

# Nothing changed: nothing is translated again.
cmake --build "$work/build" >"$work/rebuild.log" 2>&1
if grep -q "gc2cl: translating" "$work/rebuild.log"; then fail "a no-op rebuild translated again"; fi
# An edited export is translated again.
sed -i 's/y\[i\] = k \* x\[i\];/y[i] = x[i] * k;/' "$work/src/export/scale/scale.cu"
cmake --build "$work/build" >"$work/edit.log" 2>&1 || { cat "$work/edit.log"; fail "rebuild after edit"; }
grep -q "gc2cl: translating" "$work/edit.log" || fail "editing the export did not re-translate"
grep -q "x\[i\] \* k" "$work/build/scale.gc2cl/scale.cl" || fail "the edit did not reach scale.cl"

# Run from elsewhere with no kernel-dir variable: the kernels beside the executable are found.
set +e
(cd / && env -u GC2CL_KERNEL_DIR "$work/build/scale_demo") >"$work/run.log" 2>&1
rc=$?
set -e
cat "$work/run.log"
[ $rc -eq 77 ] && skip "no OpenCL device (package built and translated fine)"
[ $rc -eq 0 ] || fail "scale_demo exited $rc"
echo "cmake package: installed, found, translated at build time, re-translated on edit, ran"
