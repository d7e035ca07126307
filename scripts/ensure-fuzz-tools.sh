#!/usr/bin/env bash
# ensure-fuzz-tools.sh - clang with its libFuzzer and sanitizer runtimes
# (Debian: clang, libclang-rt-14-dev); installs them with apt-get as root,
# else says what to install and fails.
set -u
have() {
    command -v clang >/dev/null && [ -f "$(clang -print-file-name=libclang_rt.fuzzer-x86_64.a)" ]
}
if ! have; then
    if [ "$(id -u)" = 0 ]; then
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang libclang-rt-14-dev
    fi
fi
have || { echo "libFuzzer is missing: apt-get install clang libclang-rt-14-dev"; exit 1; }
