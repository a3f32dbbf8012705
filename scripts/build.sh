#!/usr/bin/env bash
# Configures and builds capnmm in build/ (Release). JOBS=N overrides the parallelism (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"${JOBS:-2}"
