#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test and run. Safe to re-run.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev fastddsgen cyclonedds-dev cyclonedds-tools
  python3 python3-yaml python3-matplotlib iproute2
  libzstd-dev liblz4-dev zlib1g-dev fastdds-tools tcpdump openssh-server openssh-client ccache
  clang libclang-rt-14-dev strace gdb  # gdb: imp_run logs the stacks of a process that will not stop
  libcli11-dev nlohmann-json3-dev libspdlog-dev
  openssl libssl-dev chromium  # DDS Security (docs/security.md), imp_live's handshake, its page test
)
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
# The MCAP interoperability test reads recordings with @mcap/core from npm, the live view's test
# talks to imp_live with @foxglove/ws-protocol; keep a Node.js that is already present (e.g. a newer one), otherwise take Debian's.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
# The npm packages of those tests, exactly as pinned in their package-lock.json.
root="$(cd "$(dirname "$0")/.." && pwd)"
for folder in tests/mcap_interop tests/live_interop; do
  (cd "$root/$folder" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
done
echo "install_deps: ${#packages[@]} packages present, npm packages of tests/mcap_interop and tests/live_interop installed"
