#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test and run. Safe to re-run.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev fastddsgen cyclonedds-dev cyclonedds-tools
  python3 python3-yaml iproute2
)
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
echo "install_deps: ${#packages[@]} packages present"
