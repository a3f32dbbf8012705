#!/usr/bin/env bash
# Tests on a fresh Debian bookworm machine: dependencies, build, every C++ and Python test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j 2
