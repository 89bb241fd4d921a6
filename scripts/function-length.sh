#!/usr/bin/env bash
# Lists the functions of lib/ (or the given files and folders) longer than MAX lines (default 80,
# DEVELOPERS.md "functions short enough to read on one screen"), longest first: lines from the
# definition's first line to its closing brace, as Universal Ctags sees them (lambdas count
# towards the function that holds them). Exit 1 when any is listed, 0 when none.
# Usage: scripts/function-length.sh [--max N] [PATH...]
set -euo pipefail
cd "$(dirname "$0")/.."
MAX=80
if [ "${1:-}" = "--max" ]; then MAX=$2; shift 2; fi
[ $# -gt 0 ] || set -- lib
command -v ctags >/dev/null || { echo "function-length: needs Universal Ctags (apt-get install universal-ctags)" >&2; exit 2; }
ctags -R --languages=C++ --c++-kinds=f --fields=+ne --extras=-{anonymous} -o - "$@" |
  awk -F'\t' -v max="$MAX" '
    { line = 0; end = 0; scope = ""
      for (i = 4; i <= NF; i++) {
        if ($i ~ /^line:/) line = substr($i, 6) + 0
        else if ($i ~ /^end:/) end = substr($i, 5) + 0
        else if ($i ~ /^function:/) scope = substr($i, 10) }
      if (scope != "" || $1 ~ /^__anon/) next  # a lambda: part of its function
      n = end - line + 1
      if (n > max) printf "%5d %s:%d %s\n", n, $2, line, $1 }' | sort -rn |
  { found=0; while IFS= read -r l; do echo "$l"; found=1; done
    if [ $found -eq 0 ]; then echo "function-length: no function over $MAX lines"; else exit 1; fi; }
