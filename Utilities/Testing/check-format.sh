#!/bin/sh
# Check that every C++ source and header of the project is formatted as .clang-format says
# (Debian 12's clang-format 14, installed by Utilities/setup.sh); the ctest SLIM::Format.
#   Utilities/Testing/check-format.sh         list the files that differ, exit 1 if any
#   Utilities/Testing/check-format.sh --fix   format them in place
set -eu
cd "$(dirname "$0")/../.."
if ! command -v clang-format >/dev/null 2>&1; then
  echo "check-format: clang-format is not installed (Utilities/setup.sh installs it)" >&2
  exit 1
fi
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  files=$(git ls-files -- '*.h' '*.cxx')
else
  files=$(find Module Utilities Testing Examples -name '*.h' -o -name '*.cxx')
fi
if [ "${1:-}" = "--fix" ]; then
  # shellcheck disable=SC2086
  clang-format -i $files
  exit 0
fi
bad=""
for f in $files; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    bad="$bad $f"
  fi
done
if [ -n "$bad" ]; then
  echo "check-format: not formatted (run Utilities/Testing/check-format.sh --fix):$bad" >&2
  exit 1
fi
echo "check-format: $(echo "$files" | wc -l) files formatted"
