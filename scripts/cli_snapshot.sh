#!/usr/bin/env bash
# Runs every command-line program on fixed inputs and writes their outputs to OUT_DIR, with a
# SHA256SUMS file over the outputs that do not hold times. Two snapshots of builds that should
# behave the same compare with `diff OUT_A/SHA256SUMS OUT_B/SHA256SUMS`.
#   usage: scripts/cli_snapshot.sh BIN_DIR OUT_DIR   (BIN_DIR holds the four tools and the demo)
set -euo pipefail
bin=$(realpath "$1")
out=$(realpath -m "$2")
rm -rf "$out"
mkdir -p "$out"
cd "$out"

# The demo's tunnel section is the input of detect and goals.
mkdir demo
"$bin/pcl_frontier_demo" demo > demo.txt
map=demo/tunnel.pcd
for chain in none count plane_distance plane_projection count,plane_projection \
             count,plane_distance,plane_projection; do
  name=${chain//,/+}
  "$bin/pcl_frontier_detect" "$map" "detect_$name.pcd" -filter "$chain" \
    -scores "scores_$name.pcd" -threads 2 > /dev/null
  "$bin/pcl_frontier_detect" "$map" "detect_kdtree_$name.pcd" -filter "$chain" \
    -search kdtree -threads 1 > /dev/null
done
"$bin/pcl_frontier_goals" "$map" goals.csv -robot 0.5,0,0 -goals goals.pcd > /dev/null
"$bin/pcl_frontier_eval" --quick --no-plots --out eval > /dev/null
"$bin/pcl_frontier_explore_sim" --scenario tunnel --seed 3 --rings 16 --columns 256 \
  --max-scans 6 --out explore > /dev/null

# Times vary from run to run (timings.csv, the demo's ms column, summary.csv's ms_per_scan):
# everything else must not.
cut -d, -f1-8 explore/summary.csv > explore/summary_without_times.csv
find . -type f ! -name SHA256SUMS ! -name 'timings.csv' ! -name 'demo.txt' ! -name summary.csv \
  ! -name '*.png' | sort | xargs sha256sum > SHA256SUMS
echo "cli_snapshot: $(wc -l < SHA256SUMS) files in $out/SHA256SUMS"
