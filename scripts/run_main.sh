#!/usr/bin/env bash
# Main job on a fresh Debian bookworm machine: dependencies, build, the two validations: Case 1
# (capillary water, out/case1/) and Case 2 (soil-water coupling, direct shear, out/case2/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
export PYTHONPATH="$PWD/build/python${PYTHONPATH:+:$PYTHONPATH}" MPLBACKEND=Agg
/usr/bin/python3 scripts/case1_contact_disk.py
/usr/bin/python3 scripts/case2_direct_shear.py
