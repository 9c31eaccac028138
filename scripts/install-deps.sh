#!/usr/bin/env bash
# Installs, with apt-get, every Debian 12 package demir needs to build, test and run.
# Idempotent: packages already present are skipped, and nothing is done when all are there.
set -euo pipefail

packages=(
  build-essential g++ cmake ninja-build pkg-config git ca-certificates
  libboost-dev libeigen3-dev libode-dev libbox2d-dev
  libzmq3-dev cppzmq-dev libsodium-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libprotobuf-dev protobuf-compiler libisal-dev libmimalloc-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib
  spin
  iproute2   # `ip netns`: the distributed test over network namespaces (tests/distributed/test_netns.cpp)
)
[[ "${DEMIR_WITH_FUZZ:-0}" == 1 ]] && packages+=(clang libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
