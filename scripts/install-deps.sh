#!/usr/bin/env bash
# Installs every Debian package helixscan's build and tests need, then the web assets.
# Idempotent: quiet and quick when everything is already there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  g++ clang lld libclang-rt-14-dev libfuzzer-14-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libnanoflann-dev libembree-dev libtbb-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libspdlog-dev
  zlib1g-dev liblzf-dev libpcap-dev libssl-dev
  libcpp-httplib-dev
  chromium
)
# The web UI's build step and browser tests run on Node.js; a machine that has it from elsewhere
# (with its own npm) keeps it, one without gets Debian's.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

. "$(dirname "$0")/apt-missing.sh"
apt_install_missing install-deps "${packages[@]}"

# Web assets come only from the committed lock file (npm ci), never from anywhere else.
root=$(cd "$(dirname "$0")/.." && pwd)
if [ -f "$root/web/package-lock.json" ]; then
  if [ ! -d "$root/web/node_modules" ] || [ "$root/web/package-lock.json" -nt "$root/web/node_modules/.package-lock.json" ]; then
    (cd "$root/web" && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
