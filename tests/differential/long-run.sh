#!/usr/bin/env bash
# The long run of the random-state generator (#19, docs/random-state.md): seeds of each
# feature group in chunks, one process per chunk, each chunk's log kept in LOGDIR. A chunk
# whose log ends with the case's summary line is done and skipped, so an interrupted run
# resumes where it stopped. Runs at nice 19 (it soaks idle CPU on a shared machine).
#   tests/differential/long-run.sh BUILD LOGDIR GROUP FIRST LAST [CHUNK]
#   e.g. tests/differential/long-run.sh build-release /tmp/longrun all 2001 10000 250
# GROUP is base, texture, fog, fragment, raster or all. Summarise the logs with
# tests/differential/summarise.py LOGDIR.
set -euo pipefail
build=$1 logdir=$2 group=$3 first=$4 last=$5 chunk=${6:-250}
exe=$build/tests/render/random_state_test
mkdir -p "$logdir"
if [ "$group" = base ]; then case_name="random state: seeds of case 1 agree with Mesa"
else case_name="random state $group: seeds agree with Mesa"; fi
scene=random_state; [ "$group" = base ] || scene=random_state_$group
for ((s = first; s <= last; s += chunk)); do
  e=$((s + chunk - 1)); ((e > last)) && e=$last
  log=$logdir/$group-$(printf %05d "$s")-$(printf %05d "$e").log
  if [ -f "$log" ] && grep -q "^$scene: seeds $s-$e, [0-9]* disagree" "$log"; then continue; fi
  # The commit the binary was built from, when the build directory records it (COMMIT).
  [ -f "$build/COMMIT" ] && echo "binary of $(cat "$build/COMMIT")" > "$log.part" || : > "$log.part"
  MGL_RANDOM_FIRST_SEED=$s MGL_RANDOM_SEEDS=$((e - s + 1)) nice -n 19 "$exe" "$case_name" >> "$log.part" 2>&1 || true
  mv "$log.part" "$log"
done
