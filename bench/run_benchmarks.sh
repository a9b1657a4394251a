#!/usr/bin/env bash
# Run the Google Benchmark programs and write doc/performance.md (tables, the machine, a profile).
#
# Usage: bench/run_benchmarks.sh [BUILD_DIR]        (default BUILD_DIR: build)
# Environment:
#   PCL_FRONTIER_BENCH_MAX_POINTS       largest cloud for our classes (default 2000000; up to 4000000)
#   PCL_FRONTIER_BENCH_MAX_POINTS_SLOW  largest cloud for the KdTreeFLANN and PCL runs (default 1000000)
#   PCL_FRONTIER_BENCH_PROFILE=0        skip the callgrind profile (on by default when valgrind exists)
#   PCL_FRONTIER_BENCH_FILTER           a --benchmark_filter regex (default: everything)
#   PCL_FRONTIER_BENCH_REPETITIONS      repetitions of the 2 M point target rows (default 5; 0: none;
#                                       skipped with a filter)
# The default run takes about 7 to 12 minutes on 2 cores (the Default/* rows run a KdTreeFLANN loop
# beside every iteration).
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
bench="$build/bench/pcl_frontier_bench"
out_md="$root/doc/performance.md"

if [ ! -x "$bench" ]; then
  cmake --build "$build" --target pcl_frontier_bench -j2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

echo "before: $(uptime)" > "$work/load.txt"
echo "Running $bench (this takes several minutes)..." >&2
"$bench" --benchmark_out="$work/bench.json" --benchmark_out_format=json \
  ${PCL_FRONTIER_BENCH_FILTER:+--benchmark_filter="$PCL_FRONTIER_BENCH_FILTER"} >&2


# The issue's target row (and its SSE2 twin) again, as repetitions: one run moves with the VM's
# speed, the median and range of several say more.
repeat_args=()
if [ -z "${PCL_FRONTIER_BENCH_FILTER:-}" ] && [ "${PCL_FRONTIER_BENCH_REPETITIONS:-5}" != "0" ]; then
  echo "Repeating the 2 M point target rows..." >&2
  "$bench" --benchmark_filter='^FrontierDetection/cell_hash(_sse2)?/neighbour_count/points:2000000/threads:2' \
    --benchmark_repetitions="${PCL_FRONTIER_BENCH_REPETITIONS:-5}" \
    --benchmark_out="$work/repeat.json" --benchmark_out_format=json > /dev/null
  repeat_args=(--repeat "$work/repeat.json")
fi

echo "after:  $(uptime)" >> "$work/load.txt"

profile_args=()
if [ "${PCL_FRONTIER_BENCH_PROFILE:-1}" != "0" ] && command -v valgrind > /dev/null; then
  echo "Profiling with callgrind on a 100 k point cloud..." >&2
  # Only the detection itself is collected (not the cloud generation or the CellHash build).
  # The pattern names FrontierFilter::applyFilter itself, with no leading wildcard: callgrind
  # toggles collection on entering every matching function, and the OpenMP body of the block
  # path (whose template arguments name applyFilterIndices) would otherwise toggle it off again.
  PCL_FRONTIER_BENCH_MAX_POINTS=100000 PCL_FRONTIER_BENCH_MAX_POINTS_SLOW=100000 \
    valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" \
      --toggle-collect='pcl_frontier::FrontierFilter<pcl::PointXYZ>::applyFilter(*' \
      "$bench" --benchmark_filter='^FrontierDetection/cell_hash/neighbour_count/points:100000/threads:1' \
      --benchmark_min_time=0.01 --benchmark_out="$work/callgrind_bench.json" --benchmark_out_format=json \
      > /dev/null 2> "$work/callgrind.log" || true
  # The same for the KdTreeFLANN path, for the instructions per point of both.
  PCL_FRONTIER_BENCH_MAX_POINTS=100000 PCL_FRONTIER_BENCH_MAX_POINTS_SLOW=100000 \
    valgrind --tool=callgrind --callgrind-out-file="$work/callgrind_kdtree.out" \
      --toggle-collect='pcl_frontier::FrontierFilter<pcl::PointXYZ>::applyFilter(*' \
      "$bench" --benchmark_filter='^FrontierDetection/kdtree/neighbour_count/points:100000/threads:1' \
      --benchmark_min_time=0.01 --benchmark_out="$work/callgrind_kdtree_bench.json" \
      --benchmark_out_format=json > /dev/null 2> "$work/callgrind_kdtree.log" || true
  if [ -s "$work/callgrind.out" ]; then
    callgrind_annotate --inclusive=no "$work/callgrind.out" 2> /dev/null | head -60 > "$work/callgrind.txt" || true
    profile_args=(--callgrind "$work/callgrind.txt"
                  --callgrind-log "$work/callgrind.log" --callgrind-kdtree-log "$work/callgrind_kdtree.log"
                  --callgrind-bench "$work/callgrind_bench.json"
                  --callgrind-kdtree-bench "$work/callgrind_kdtree_bench.json")
  fi
fi

lscpu > "$work/lscpu.txt" 2>&1 || echo "lscpu not available" > "$work/lscpu.txt"
cxx="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt" | head -n 1)"
flags="$(sed -n 's/^CMAKE_CXX_FLAGS_RELEASE:[A-Z]*=//p' "$build/CMakeCache.txt" | head -n 1)"
{
  "${cxx:-c++}" --version | head -n 1
  echo "CMAKE_CXX_FLAGS_RELEASE: ${flags}"
} > "$work/compiler.txt" 2>&1

mkdir -p "$root/doc"
python3 "$root/bench/write_performance_md.py" --json "$work/bench.json" --lscpu "$work/lscpu.txt" \
  --compiler "$work/compiler.txt" --notes "$root/bench/performance_notes.md" --load "$work/load.txt" \
  "${profile_args[@]}" "${repeat_args[@]}" --out "$out_md.tmp"
mv "$out_md.tmp" "$out_md"
# The results behind the tables (not the profiler's raw logs), to regenerate the page:
# write_performance_md.py --help.
results="$root/bench/results"
mkdir -p "$results"
cp "$work"/bench.json "$work"/lscpu.txt "$work"/compiler.txt "$work"/load.txt "$results/"
cp "$work"/callgrind*_bench.json "$results/" 2> /dev/null || true
rm -f "$results/repeat.json"   # none from an earlier run beside this one's results
cp "$work"/repeat.json "$results/" 2> /dev/null || true
echo "Wrote $out_md" >&2
