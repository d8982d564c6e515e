#!/usr/bin/env bash
# Runs two helixscan binaries on the same inputs — the demo and `process` of the shared Kurt3D
# scans 000 and 001 — and compares every output file byte for byte, report.json with its
# timing_ms and paths taken out (they differ from run to run and folder to folder). Exits non-zero
# on any difference: the check that a refactoring left the outputs as they were.
#   scripts/check-identical-outputs.sh BIN_BEFORE BIN_AFTER [KURT3D_DIR]
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 BIN_BEFORE BIN_AFTER [KURT3D_DIR]" >&2
  exit 2
fi
before=$1
after=$2
kurt=${3:-/work/shared/data/real/3dtk-kurt3d}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run_all() {  # BIN DIR
  "$1" demo -o "$2/demo" >/dev/null
  for scan in scan000 scan001; do
    "$1" process "$kurt/$scan.3d" -o "$2/$scan" >/dev/null
  done
}
run_all "$before" "$work/before"
run_all "$after" "$work/after"

python3 - "$work/before" "$work/after" <<'PY'
import json, os, sys

before, after = sys.argv[1], sys.argv[2]

def files(root):
    return sorted(os.path.relpath(os.path.join(d, f), root)
                  for d, _, names in os.walk(root) for f in names)

def strip(report):
    # Times and the folders written to differ from run to run; everything else must not.
    report.pop("timing_ms", None)
    report.pop("outputs", None)
    report.get("input", {}).pop("path", None)
    return report

failed = False
names_before, names_after = files(before), files(after)
if names_before != names_after:
    print("different files:", sorted(set(names_before) ^ set(names_after)))
    failed = True
for name in sorted(set(names_before) & set(names_after)):
    a = os.path.join(before, name)
    b = os.path.join(after, name)
    if os.path.basename(name) == "report.json":
        # Key order matters (SPEC §4.1): compare the stripped reports as ordered JSON text.
        ja = json.dumps(strip(json.load(open(a), object_pairs_hook=dict)))
        jb = json.dumps(strip(json.load(open(b), object_pairs_hook=dict)))
        same = ja == jb
    else:
        same = open(a, "rb").read() == open(b, "rb").read()
    print(("same  " if same else "DIFFERS ") + name)
    failed = failed or not same
sys.exit(1 if failed else 0)
PY
