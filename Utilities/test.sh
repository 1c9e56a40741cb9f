#!/bin/sh
# Run the whole SLIM-VTK test suite (C++, Python, CLI; rendering tests on the egl and x11
# backends). Extra arguments go to ctest, e.g. `Utilities/test.sh -L egl`.
set -eu
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
exec ctest --test-dir build --output-on-failure --parallel "$jobs" "$@"
