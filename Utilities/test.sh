#!/bin/sh
# Run the whole SLIM-VTK test suite (C++, Python, CLI; rendering tests on the egl and x11
# backends), then the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (build-asan/, from Utilities/setup.sh; egl only). Extra arguments go to both ctest runs,
# e.g. `Utilities/test.sh -L egl`. SLIM_SANITIZE_BUILD=0 skips the sanitizer run.
set -eu
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
status=0
ctest --test-dir build --output-on-failure --parallel "$jobs" "$@" || status=1
if [ "${SLIM_SANITIZE_BUILD:-1}" != 0 ]; then
  if [ ! -f build-asan/CTestTestfile.cmake ]; then
    echo "test: no build-asan/ (Utilities/setup.sh builds it)" >&2
    exit 1
  fi
  echo "test: the sanitizer build (build-asan/)"
  ctest --test-dir build-asan --output-on-failure --parallel "$jobs" "$@" || status=1
fi
exit "$status"
