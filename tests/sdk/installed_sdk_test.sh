#!/bin/sh
# Builds examples/patrol_task against an installed demir, as an outside author would:
# install, configure with only CMAKE_PREFIX_PATH, build, then use the installed programs to
# find the plugin (DEMIR_PLUGIN_PATH), run its contract suite, and validate and run a mission.
# usage: installed_sdk_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 src=$2 work=$3
prefix=$work/prefix
rm -rf "$work"
mkdir -p "$work"

cmake=${CMAKE:-cmake} ctest=${CTEST:-ctest}
step() { echo "== $*"; }

step "install $build into $prefix"
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log"
for f in include/demir/sdk/register.hpp include/demir/version.hpp lib/cmake/demir/demirConfig.cmake \
         lib/cmake/demir/demirConfigVersion.cmake lib/cmake/demir/demirTargets.cmake \
         lib/cmake/demir/DemirPlugin.cmake bin/demir bin/demir_task_type_contract bin/demir_cost_function_contract; do
  [ -e "$prefix/$f" ] || { echo "missing from the install: $f"; exit 1; }
done
ls "$prefix"/lib/libdemir.so* > /dev/null
ls "$prefix"/lib/demir/plugins/libdemir_*.so > /dev/null

step "configure and build examples/patrol_task against the install"
# Only the prefix: nothing of the build tree may leak into the example's build.
"$cmake" -S "$src/examples/patrol_task" -B "$work/patrol" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_PREFIX_PATH="$prefix" -DDEMIR_WERROR=ON > "$work/configure.log"
"$cmake" --build "$work/patrol" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
plugin_dir=$work/patrol/plugins
[ -f "$plugin_dir/libdemir_patrol.so" ] || { echo "no plugin built in $plugin_dir"; exit 1; }

export DEMIR_PLUGIN_PATH="$plugin_dir"
step "installed demir lists patrol"
"$prefix/bin/demir" plugins > "$work/plugins.txt"
grep -q "patrol" "$work/plugins.txt" || { cat "$work/plugins.txt"; echo "patrol not listed"; exit 1; }

step "installed task-type contract suite on patrol"
"$prefix/bin/demir_task_type_contract" --plugin patrol --fixture "$src/examples/patrol_task/patrol_fixture.yaml"

step "the example's own CTest test runs the imported demir::task_type_contract"
"$ctest" --test-dir "$work/patrol" --output-on-failure

step "installed demir validates and runs the example mission (exit 0: achieved)"
"$prefix/bin/demir" validate "$src/examples/patrol_task/config.yaml"
"$prefix/bin/demir" run "$src/examples/patrol_task/config.yaml" --out "$work/run" --quiet
step "installed into the demir prefix, patrol is found without DEMIR_PLUGIN_PATH"
"$cmake" --install "$work/patrol" --prefix "$prefix" > "$work/install-patrol.log"
[ -f "$prefix/lib/demir/plugins/libdemir_patrol.so" ] || { echo "patrol not installed into lib/demir/plugins"; exit 1; }
unset DEMIR_PLUGIN_PATH
"$prefix/bin/demir" plugins > "$work/plugins-installed.txt"
grep -q "patrol" "$work/plugins-installed.txt" || { cat "$work/plugins-installed.txt"; echo "installed patrol not found"; exit 1; }
echo "installed SDK: ok"
