#!/bin/sh
# Builds examples/patrol_task and examples/recharge_task against an installed demir, as an
# outside author would:
# install, configure with only CMAKE_PREFIX_PATH, build, then use the installed programs to
# find the plugin (DEMIR_PLUGIN_PATH), run its contract suite, and validate and run a mission.
# usage: test_installed_sdk.sh BUILD_DIR SOURCE_DIR WORK_DIR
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

# Each example as an outside author builds it: configure with only the prefix (nothing of the
# build tree may leak in), build, find the plugin through DEMIR_PLUGIN_PATH, run the installed
# contract suite on it, and validate and run its mission (exit 0: achieved).
example() {
  name=$1 id=$2
  step "configure and build examples/$name against the install"
  "$cmake" -S "$src/examples/$name" -B "$work/$id" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_PREFIX_PATH="$prefix" -DDEMIR_WERROR=ON > "$work/configure-$id.log"
  "$cmake" --build "$work/$id" > "$work/build-$id.log" || { cat "$work/build-$id.log"; exit 1; }
  plugin_dir=$work/$id/plugins
  [ -f "$plugin_dir/libdemir_$id.so" ] || { echo "no plugin built in $plugin_dir"; exit 1; }

  export DEMIR_PLUGIN_PATH="$plugin_dir"
  step "installed demir lists $id"
  "$prefix/bin/demir" plugins > "$work/plugins-$id.txt"
  grep -q "$id" "$work/plugins-$id.txt" || { cat "$work/plugins-$id.txt"; echo "$id not listed"; exit 1; }

  step "installed task-type contract suite on $id"
  "$prefix/bin/demir_task_type_contract" --plugin "$id" --fixture "$src/examples/$name/${id}_fixture.yaml"

  step "the example's own CTest test runs the imported demir::task_type_contract"
  "$ctest" --test-dir "$work/$id" --output-on-failure

  step "installed demir validates and runs the $name mission (exit 0: achieved)"
  "$prefix/bin/demir" validate "$src/examples/$name/config.yaml"
  "$prefix/bin/demir" run "$src/examples/$name/config.yaml" --out "$work/run-$id" --quiet

  step "installed into the demir prefix, $id is found without DEMIR_PLUGIN_PATH"
  "$cmake" --install "$work/$id" --prefix "$prefix" > "$work/install-$id.log"
  [ -f "$prefix/lib/demir/plugins/libdemir_$id.so" ] || { echo "$id not installed into lib/demir/plugins"; exit 1; }
  unset DEMIR_PLUGIN_PATH
  "$prefix/bin/demir" plugins > "$work/plugins-installed-$id.txt"
  grep -q "$id" "$work/plugins-installed-$id.txt" || { cat "$work/plugins-installed-$id.txt"; echo "installed $id not found"; exit 1; }
}
example patrol_task patrol
example recharge_task recharge
echo "installed SDK: ok"
