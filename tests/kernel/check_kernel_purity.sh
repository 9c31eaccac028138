#!/usr/bin/env bash
# The kernel knows no engine: no Box2D, ODE or ZeroMQ header in framework/, and libdemir links
# none of them. Usage: check_kernel_purity.sh FRAMEWORK_DIR LIBDEMIR
set -u
framework=$1 lib=$2
status=0
if hits=$(grep -rnE '#[[:space:]]*include[[:space:]]*[<"](box2d/|Box2D/|ode/|zmq|cppzmq)' "$framework"); then
  echo "kernel includes an engine header:"; echo "$hits"; status=1
fi
needed=$(readelf -d "$lib" | grep NEEDED) || { echo "cannot read $lib"; exit 1; }
if echo "$needed" | grep -qiE 'box2d|libode|zmq'; then
  echo "libdemir links an engine:"; echo "$needed" | grep -iE 'box2d|libode|zmq'; status=1
fi
[[ $status == 0 ]] && echo "kernel is engine-free: $(echo "$needed" | wc -l) libraries needed, none of Box2D, ODE, ZeroMQ"
exit $status
