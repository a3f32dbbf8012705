#!/usr/bin/env bash
# Main job on a fresh Debian bookworm machine: dependencies, build, Case 1 validation (out/case1/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
PYTHONPATH="$PWD/build/python${PYTHONPATH:+:$PYTHONPATH}" MPLBACKEND=Agg \
  /usr/bin/python3 scripts/case1_contact_disk.py
