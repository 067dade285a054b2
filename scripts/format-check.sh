#!/usr/bin/env bash
# Every tracked .h/.cpp outside third_party/ must be clang-formatted (.clang-format), except the
# files listed in scripts/format-pending.txt: written before this check existed, they get
# formatted in commits of their own (a whole-tree reformat would conflict with every open
# branch). A listed file that is already formatted fails the check too, so the list only shrinks.
# Usage: scripts/format-check.sh [SOURCE_DIR]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
command -v clang-format > /dev/null || { echo "format-check: clang-format not installed (scripts/setup.sh)" >&2; exit 1; }
pending=scripts/format-pending.txt
status=0
while IFS= read -r f; do
  if grep -qxF "$f" "$pending"; then
    if clang-format --dry-run --Werror "$f" > /dev/null 2>&1; then
      echo "format-check: $f is formatted now: remove it from $pending"; status=1
    fi
  elif ! clang-format --dry-run --Werror "$f" > /dev/null 2>&1; then
    echo "format-check: $f is not clang-formatted (run: clang-format -i $f)"; status=1
  fi
done < <(git ls-files '*.h' '*.cpp' | grep -v '^third_party/')
# Obvious lint: no tabs, no trailing whitespace in C++ sources.
if git ls-files '*.h' '*.cpp' | grep -v '^third_party/' | xargs grep -nP '\t| +$' > /tmp/format-lint.$$ 2>/dev/null; then
  head -20 /tmp/format-lint.$$; echo "format-check: tabs or trailing whitespace (above)"; status=1
fi
rm -f /tmp/format-lint.$$
exit $status
