#!/usr/bin/env bash
# Installs the Debian packages the peer benchmarks compare against (PCL for
# bench_triangulate_pcl). Not part of install-deps.sh: nothing in the build or tests needs them.
# Idempotent.
set -euo pipefail

packages=(libpcl-dev)

. "$(dirname "$0")/apt-missing.sh"
apt_install_missing install-peers "${packages[@]}"
