#!/usr/bin/env bash
# Builds tests/cmake (rmk through add_subdirectory) and runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v cmake >/dev/null; then
    if [ "$(id -u)" = 0 ]; then
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq cmake
    fi
    command -v cmake >/dev/null || { echo "cmake is missing: apt-get install cmake"; exit 1; }
fi
cmake -S tests/cmake -B build/cmake -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/cmake
./build/cmake/consumer
