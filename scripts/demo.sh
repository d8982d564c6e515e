#!/usr/bin/env bash
# make demo: the embedded default — scan a chapter-4 scene on the virtual rig, process it, and
# say where the outputs are (helixscan demo prints the paths).
set -euo pipefail
bin=${1:-build/release/src/cli/helixscan}
root=$(cd "$(dirname "$0")/.." && pwd)
"$bin" demo -o "$root/out/demo"
