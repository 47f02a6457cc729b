#!/usr/bin/env bash
# Runs the listed seeds of one feature group (base, texture, fog, fragment, raster, all)
# and prints each disagreement's reduced state, then the seeds that still disagree:
#   tests/differential/seeds.sh BUILD GROUP SEED...
set -uo pipefail
build=$1 group=$2; shift 2
if [ "$group" = base ]; then case_name="random state: seeds of case 1 agree with Mesa"
else case_name="random state $group: seeds agree with Mesa"; fi
left=()
for s in "$@"; do
  out=$(MGL_RANDOM_FIRST_SEED=$s MGL_RANDOM_SEEDS=1 "$build/tests/render/random_state_test" "$case_name" 2>&1)
  if grep -q "seeds $s-$s, 1 disagree" <<<"$out"; then
    left+=("$s")
    sed -n '/ disagrees: /,/: seeds /p' <<<"$out" | sed '$d'
  fi
done
echo "$group: ${#left[@]} of $# disagree: ${left[*]}"
