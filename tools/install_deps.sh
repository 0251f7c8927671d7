#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test and run. Safe to re-run.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev fastddsgen cyclonedds-dev cyclonedds-tools
  python3 python3-yaml python3-matplotlib iproute2
  libzstd-dev liblz4-dev zlib1g-dev fastdds-tools tcpdump openssh-server openssh-client ccache
  clang libclang-rt-14-dev strace
  libcli11-dev nlohmann-json3-dev libspdlog-dev
  openssl libssl-dev   # DDS Security: imp_deploy keys, the identity checks (docs/security.md)
)
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
# The MCAP interoperability test reads recordings with @mcap/core from npm; keep a Node.js that is
# already present (e.g. a newer one), otherwise take Debian's.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
# The npm packages of that test, exactly as pinned in its package-lock.json.
root="$(cd "$(dirname "$0")/.." && pwd)"
(cd "$root/tests/mcap_interop" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
echo "install_deps: ${#packages[@]} packages present, npm packages of tests/mcap_interop installed"
