#!/usr/bin/env bash
# Checks that two builds of flotilla give the same numbers for every diagram in diagrams/:
# byte-identical signals.csv, metrics.json and comparison.json, and identical sweep
# cases.csv (on a short horizon). For refactorings that must not change behaviour:
#   git worktree add /tmp/before <commit> && (cd /tmp/before && bash scripts/build.sh)
#   bash scripts/same_outputs.sh /tmp/before/build/flotilla build/flotilla
# Exits 1 naming every file that differs.
set -euo pipefail
cd "$(dirname "$0")/.."
if (($# != 2)); then
  echo "usage: bash scripts/same_outputs.sh OLD_FLOTILLA NEW_FLOTILLA" >&2
  exit 2
fi
old=$1 new=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
differ=0
checked=0

# Runs "$@" with each binary into $work/{old,new}/$name and compares the files named.
both() {
  local name=$1 files=$2
  shift 2
  for side in old new; do
    local bin=$old
    [[ $side == new ]] && bin=$new
    "$bin" "$@" --out "$work/$side/$name" >"$work/$side.$name.log" 2>&1 ||
      echo "note: $side exited $? on $name (compared all the same)"
  done
  local f
  for f in $(cd "$work/old/$name" && eval "ls -d $files" 2>/dev/null); do
    checked=$((checked + 1))
    if ! cmp -s "$work/old/$name/$f" "$work/new/$name/$f"; then
      echo "DIFFERS: $name/$f"
      differ=1
    fi
  done
}

for diagram in diagrams/examples/*.json; do
  both "examples_$(basename "$diagram" .json)" "signals.csv metrics.json" run "$diagram"
done
both paper "*/signals.csv */metrics.json comparison.json" \
  compare diagrams/paper/formation.json --variant adaptation=pndsc,ndsc
both paper_position "*/signals.csv */metrics.json comparison.json" \
  compare diagrams/paper/formation.json --variant information=velocity,position
for study in diagrams/paper/studies/*.json; do
  both "study_$(basename "$study" .json)" "cases.csv summary.json" sweep "$study" --quiet \
    --t-final 2 --seeds 2
done
echo "same_outputs: $checked files compared"
if ((differ)); then
  echo "same_outputs: outputs differ" >&2
  exit 1
fi
echo "same_outputs: identical"
