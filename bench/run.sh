#!/usr/bin/env bash
# The full benchmark run behind docs/performance.md.
#
# Mesa's speed depends on whether glibc hands its per-frame buffers back to the kernel
# (page faults are slow on these machines; see docs/performance.md), so minigl-bench runs
# twice: plain, and with glibc told to keep memory (Mesa's steady state). Each run
# alternates miniGL and Mesa in one process. The summary takes, per workload and size,
# the run in which Mesa was faster and quotes miniGL/Mesa from that run: the ratio is
# always against Mesa at its best, and always between figures measured side by side.
# Then the first frame: minigl-first-frame and mesa-first-frame, each a fresh process
# linked with only its own library, timed from outside (wall time, CPU time, peak RSS).
# Last, minigl-bandwidth: memset/memcpy bandwidth, the physical limit for clears.
#
# usage: bench/run.sh [-b BUILD_DIR] [-o OUT_DIR] [-n FIRST_FRAME_RUNS] [-F] [-B] [-- BENCH_OPTIONS...]
#   (results: plain.csv, steady.csv, first-frame.txt, bandwidth.csv, summary.md)
#   -b  build tree with bench/minigl-bench (default: build-bench, else build, next to bench/)
#   -o  where plain.csv, steady.csv, first-frame.txt and summary.md go (default BUILD_DIR/bench-results)
#   -n  timed first-frame runs per side (default 5; the median is reported)
#   -F  skip the first-frame measurement
#   -B  skip the two bench runs and summarize the CSVs already in OUT_DIR
#   BENCH_OPTIONS are passed to both minigl-bench runs (e.g. --quick, --size 512x512)
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=""
out=""
runs=5
first_frame=1
bench_runs=1
while getopts "b:o:n:FBh" opt; do
  case $opt in
    b) build=$OPTARG ;;
    o) out=$OPTARG ;;
    n) runs=$OPTARG ;;
    F) first_frame=0 ;;
    B) bench_runs=0 ;;
    h) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[[ ${1:-} == "--" ]] && shift

if [[ -z $build ]]; then
  for candidate in "$here/../build-bench" "$here/../build"; do
    if [[ -x $candidate/bench/minigl-bench ]]; then build=$candidate; break; fi
  done
fi
bench=${build:+$build/bench/minigl-bench}
if [[ -z $bench || ! -x $bench ]]; then
  echo "run.sh: no minigl-bench found; build it first, e.g." >&2
  echo "  cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DMINIGL_BUILD_TESTS=OFF && ninja -C build-bench" >&2
  exit 1
fi
build=$(cd "$build" && pwd)
out=${out:-$build/bench-results}
mkdir -p "$out"

steady_tunables="glibc.malloc.mmap_threshold=67108864:glibc.malloc.trim_threshold=268435456"

if ((bench_runs)); then
  echo "== minigl-bench, plain malloc ==" >&2
  env -u GLIBC_TUNABLES "$bench" --csv "$@" | tee "$out/plain.csv" >&2
  echo "== minigl-bench, GLIBC_TUNABLES=$steady_tunables ==" >&2
  GLIBC_TUNABLES=$steady_tunables "$bench" --csv "$@" | tee "$out/steady.csv" >&2
elif [[ ! -s $out/plain.csv || ! -s $out/steady.csv ]]; then
  echo "run.sh: -B needs plain.csv and steady.csv in $out" >&2
  exit 1
fi

first_frame_file="$out/first-frame.txt"
: >"$first_frame_file"
if ((first_frame)); then
  echo "== first frame: $runs runs per side, alternating, after one untimed run each ==" >&2
  launch=$build/bench/minigl-bench-launch
  result=$(mktemp)
  trap 'rm -f "$result"' EXIT
  for i in $(seq 0 "$runs"); do
    for side in minigl mesa; do
      program=$build/bench/$side-first-frame
      said=$(env -u GLIBC_TUNABLES "$launch" -o "$result" "$program") || true
      read -r wall rss status cpu <"$result"
      if [[ $status != 0 ]]; then
        echo "run.sh: $program failed (status $status)" >&2
        exit 1
      fi
      # Run 0 only fills the page cache.
      if ((i > 0)); then echo "$side $wall $rss $cpu $said" >>"$first_frame_file"; fi
    done
  done
fi

bandwidth_file="$out/bandwidth.csv"
if [[ -x $build/bench/minigl-bandwidth ]]; then
  echo "== memset/memcpy bandwidth ==" >&2
  "$build/bench/minigl-bandwidth" | tee "$bandwidth_file" >&2
else
  : >"$bandwidth_file"
fi

# Read-only: which commit the build came from (uncommitted changes are not shown).
commit=$(git -C "$here/.." rev-parse --short HEAD 2>/dev/null || echo unknown)

python3 - "$out/plain.csv" "$out/steady.csv" "$first_frame_file" "$commit" "$bandwidth_file" <<'EOF' | tee "$out/summary.md"
import csv, statistics, sys

def load(path):
    header, rows = [], {}
    with open(path) as f:
        lines = f.read().splitlines()
    header = [l[2:] for l in lines if l.startswith("# ")]
    for r in csv.DictReader(l for l in lines if not l.startswith("#")):
        rows[(r["workload"], int(r["width"]), int(r["height"]))] = r
    return header, rows

plain_header, plain = load(sys.argv[1])
steady_header, steady = load(sys.argv[2])
print(f"Source commit: {sys.argv[4]}")
print("Plain run:")
for h in plain_header[:-1]:
    print("    " + h)
print("Steady-malloc run:")
for h in steady_header[:1] + [h for h in steady_header if h.startswith("environment")]:
    print("    " + h)
print()
print("| workload | size | miniGL ms (plain) | miniGL ms (steady) | Mesa ms (plain) | Mesa ms (steady) "
      "| miniGL / Mesa best | equal px |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for key, p in plain.items():
    s = steady.get(key)
    if s is None:
        continue
    mp, ms = float(p["mesa_ms"]), float(s["mesa_ms"])
    best = p if mp <= ms else s
    ratio = float(best["minigl_ms"]) / float(best["mesa_ms"])
    tag = "plain" if best is p else "steady"
    print(f"| {key[0]} | {key[1]}x{key[2]} | {float(p['minigl_ms']):.3f} | {float(s['minigl_ms']):.3f} "
          f"| {mp:.3f} | {ms:.3f} | {ratio:.3f} ({tag}) | {float(p['equal_pixels_pct']):.2f}% |")
print()
print("ratio: miniGL / Mesa within the run where Mesa was faster (named); below 1 means miniGL is faster.")

ff = {}
with open(sys.argv[3]) as f:
    for line in f:
        side, wall, rss, cpu, said = line.split(" ", 4)
        ff.setdefault(side, []).append((float(wall), int(rss), float(cpu), said.strip()))
if ff:
    print()
    print("First frame (fresh process, context, one 512x512 frame of 'triangles', exit); medians of "
          f"{len(ff['minigl'])} runs:")
    print()
    print("| | wall s | CPU s (user+sys) | peak RSS MiB | the program's own split (last run) |")
    print("|---|---:|---:|---:|---|")
    med = {}
    for side in ("minigl", "mesa"):
        runs = ff[side]
        med[side] = (statistics.median(r[0] for r in runs), statistics.median(r[2] for r in runs),
                     statistics.median(r[1] for r in runs) / 1024.0)
        print(f"| {side} | {med[side][0]:.3f} | {med[side][1]:.3f} | {med[side][2]:.1f} | {runs[-1][3]} |")
    m, g = med["minigl"], med["mesa"]
    print(f"| miniGL / Mesa | {m[0] / g[0]:.3f} | {m[1] / g[1]:.3f} | {m[2] / g[2]:.3f} | |")

with open(sys.argv[5]) as f:
    bw = [r for r in csv.DictReader(l for l in f if not l.startswith("#"))]
if bw:
    print()
    print("Physical limit (minigl-bandwidth: memset/memcpy over a colour + depth buffer, 8 bytes per pixel), "
          "beside miniGL's clear (from the run where Mesa was faster):")
    print()
    print("| size | threads | memset GB/s | memcpy GB/s | clear at memset speed, ms | miniGL clear ms | miniGL clear GB/s |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for r in bw:
        w, h = (int(v) for v in r["size"].split("x"))
        p, s = plain.get(("clear", w, h)), steady.get(("clear", w, h))
        mine = ""
        if p and s:
            best = p if float(p["mesa_ms"]) <= float(s["mesa_ms"]) else s
            ms = float(best["minigl_ms"])
            mine = f"{ms:.3f} | {int(r['bytes']) / (ms * 1e6):.1f}"
        else:
            mine = " | "
        print(f"| {r['size']} | {r['threads']} | {r['memset_gbs']} | {r['memcpy_gbs']} | {r['clear_bound_ms']} | {mine} |")
EOF
echo "run.sh: results in $out" >&2
