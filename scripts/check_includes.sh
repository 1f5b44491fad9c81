#!/bin/bash
# The floors of swarmforage, lowest first: a file may include its own folder and folders on
# lower floors, never a folder on its own floor or above (folders on one floor know nothing of
# each other). This list is the one place the order is written; docs/architecture.md draws it,
# and each folder's CMake target links only folders below it. Run by ctest (layout.includes).
#   scripts/check_includes.sh [SOURCE_DIR]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
floors=(
  "core"
  "spatial"
  "world clustering"
  "motion"
  "controllers"
  "sim"
  "config viewer"
  "sweep cluster fidelity argos_import"
  "store"
  "evolve"
  "cli"
  "apps"
)
declare -A floor_of
for i in "${!floors[@]}"; do
  for folder in ${floors[$i]}; do floor_of[$folder]=$i; done
done
declare -A part_of=([viewer_assets]=viewer)  # generated into the build tree by src/viewer

cd "$root"
mapfile -t files < <(find src apps -type f \( -name '*.h' -o -name '*.cpp' \) | sort)
if [ "${#files[@]}" -eq 0 ]; then
  echo "FAIL: no sources found under $root/src and $root/apps"
  exit 1
fi
status=0
for file in "${files[@]}"; do
  case $file in
    apps/*) folder=apps ;;
    *) folder=${file#src/}; folder=${folder%%/*} ;;
  esac
  if [ -z "${floor_of[$folder]:-}" ]; then
    echo "$file: folder '$folder' is on no floor (add it to scripts/check_includes.sh)"
    status=1
  fi
done
# One pass over every file: "file:line:#include "target/...".
pattern='^[[:space:]]*#[[:space:]]*include[[:space:]]*"[A-Za-z0-9_]+/'
while IFS=: read -r file line text; do
  case $file in
    apps/*) folder=apps ;;
    *) folder=${file#src/}; folder=${folder%%/*} ;;
  esac
  own=${floor_of[$folder]:-}
  [ -n "$own" ] || continue  # reported above
  target=${text#*\"}
  target=${target%%/*}
  target=${part_of[$target]:-$target}
  to=${floor_of[$target]:-}
  if [ -z "$to" ]; then
    echo "$file:$line: includes '$target/', which is on no floor"
    status=1
  elif [ "$target" != "$folder" ] && [ "$to" -ge "$own" ]; then
    echo "$file:$line: '$folder' (floor $own) includes '$target/' (floor $to): upward or sideways"
    status=1
  fi
done < <(grep -HnE "$pattern" "${files[@]}" || true)

[ "$status" -eq 0 ] && echo "PASS: ${#files[@]} files include only their own folder and lower floors"
exit "$status"
