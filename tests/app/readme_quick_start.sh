#!/usr/bin/env bash
# The README's quick start, literally: the commands of the code block after <!-- quick-start -->, run one
# by one in an empty folder with `wearplace` standing for the built binary.
#   readme_quick_start.sh WEARPLACE_BINARY SOURCE_DIR
set -euo pipefail
binary=$1 source=$2
commands=$(awk '/<!-- quick-start -->/ {found=1; next} found && /^```/ {if (open) exit; open=1; next} found && open {print}' "$source/README.md")
[ -n "$commands" ] || { echo "FAIL: no quick-start block in README.md" >&2; exit 1; }
work=$(mktemp -d /tmp/wearplace-quick-start-XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
while IFS= read -r line; do
  [ -z "$line" ] && continue
  case "$line" in
    wearplace\ *) ;;
    *) echo "FAIL: the quick start has a line that is not a wearplace command: $line" >&2; exit 1 ;;
  esac
  echo "+ $line"
  # shellcheck disable=SC2086
  "$binary" ${line#wearplace } >"$work/last.out" 2>"$work/last.err" || { echo "FAIL ($?): $line" >&2; cat "$work/last.err" >&2; exit 1; }
done <<< "$commands"
test -s my-cell/results/index.html || { echo "FAIL: the quick start gave no report" >&2; exit 1; }
echo "quick start: every command ran; report at my-cell/results/index.html"
