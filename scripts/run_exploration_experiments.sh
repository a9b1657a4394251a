#!/bin/bash
# The autonomous-exploration experiments of doc/exploration.md (issue 19 items 4 and 5): every
# world explored by every method, one process per (world, method) so that the cheap runs land
# first, then the pose-drift runs on one world; each run's command, wall time and the machine's
# load before and after go to $OUT/runs.log. Then tools/analysis/exploration_report.py merges
# the CSVs, draws doc/figures/exploration/<world>_coverage.png and writes the tables.
#
#   scripts/run_exploration_experiments.sh            # everything, 1 run at a time
#   JOBS=2 WORLDS="mine labyrinth" METHODS="point_cloud voxel" scripts/run_exploration_experiments.sh
#   DRIFTS="" ...                                     # no drift runs (an empty list: none)
set -euo pipefail
cd "$(dirname "$0")/.."

EXE=${EXE:-build/tools/pcl_frontier_explore_sim}
OUT=${OUT:-out/exploration}
WORLDS=${WORLDS-"tunnel cave urban mine labyrinth"}
METHODS=${METHODS-"point_cloud voxel"}
DRIFT_WORLDS=${DRIFT_WORLDS-"mine"}
DRIFT_METHODS=${DRIFT_METHODS-"point_cloud voxel"}
DRIFTS=${DRIFTS-"0.01 0.03"}
THREADS=${THREADS:-2}
JOBS=${JOBS:-1}
EXTRA=${EXTRA:-}

# The start of each world: its centre line's node 0 at sensor height (seed 1).
declare -A START=([tunnel]=0,0,1 [cave]=0,0,1 [urban]=-0.2,0,1 [mine]=-10,0,0.9
                  [labyrinth]=0,0,1)

mkdir -p "$OUT"
[ -x "$EXE" ] || { echo "no $EXE: build the pcl_frontier_explore_sim target" >&2; exit 1; }

# One run: WORLD METHOD DRIFT (DRIFT "-" for none) into $OUT/WORLD/METHOD[_drift_D].
run_one () {
  local world=$1 method=$2 drift=$3 dir args
  dir="$OUT/$world/$method"
  args=(--scenario "$world" --autonomous --start "${START[$world]}" --methods "$method"
        --threads "$THREADS")
  if [ "$drift" != "-" ]; then
    dir="${dir}_drift_$drift"
    args+=(--pose-drift "$drift")
  fi
  # shellcheck disable=SC2206
  args+=($EXTRA --out "$dir")
  mkdir -p "$dir"
  local before after start end
  before=$(uptime | sed 's/.*load average: //')
  start=$(date +%s)
  if "$EXE" "${args[@]}" > "$dir/stdout.txt" 2> "$dir/stderr.txt"; then status=ok; else
    status="failed ($?)"; fi
  end=$(date +%s)
  after=$(uptime | sed 's/.*load average: //')
  printf '%s | %s %s | %d s wall | load before %s, after %s | %s\n' "$(date -u +%FT%TZ)" \
    "$EXE" "${args[*]}" $((end - start)) "$before" "$after" "$status" >> "$OUT/runs.log"
}
export -f run_one
export EXE OUT THREADS EXTRA
export START_DEF
START_DEF=$(declare -p START)

{
  for method in $METHODS; do for world in $WORLDS; do echo "$world $method -"; done; done
  for drift in $DRIFTS; do for method in $DRIFT_METHODS; do for world in $DRIFT_WORLDS; do
    echo "$world $method $drift"; done; done; done
} | xargs -P "$JOBS" -L 1 bash -c 'eval "$START_DEF"; run_one "$@"' _

/usr/bin/python3 tools/analysis/exploration_report.py "$OUT" doc/figures/exploration
