#!/usr/bin/env python3
"""Write doc/performance.md from the Google Benchmark JSON of pcl_frontier_bench.

Every figure in the tables is read from the JSON of the run (or derived from it, as stated next
to the table); the machine section is the output of lscpu and the compiler's --version.
"""
import argparse
import datetime
import json
import re


def parse(path):
    with open(path) as f:
        data = json.load(f)
    runs = {}
    for b in data["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        parts = b["run_name"].split("/")
        family = "/".join(p for p in parts if ":" not in p)
        args = {}
        for p in parts:
            m = re.match(r"^([a-z_]+):(\d+(?:\.\d+)?)$", p)
            if m and m.group(1) not in ("min_time", "iterations", "real_time"):
                args[m.group(1)] = int(float(m.group(2)))
        unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
        b["seconds"] = b["real_time"] * unit
        runs[(family, args.get("points", args.get("map_points")), args.get("threads", 1))] = b
    return data.get("context", {}), runs


def mps(value):
    return "%.3g" % (value / 1e6)


def size_label(n):
    return "%gk" % (n / 1e3) if n < 1e6 else "%gM" % (n / 1e6)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", required=True)
    ap.add_argument("--lscpu", required=True)
    ap.add_argument("--compiler", required=True)
    ap.add_argument("--notes")
    ap.add_argument("--callgrind")
    ap.add_argument("--callgrind-inclusive")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    context, runs = parse(a.json)

    sizes = sorted({k[1] for k in runs if k[1] and not k[0].startswith(("Incremental", "Memory"))})
    threads = sorted({k[2] for k in runs if not k[0].startswith(("ReadBandwidth",))})
    families = []
    for k in runs:
        if k[0] not in families and "points_per_s" in runs[k]:
            families.append(k[0])

    def rate(family, n, t):
        b = runs.get((family, n, t))
        return b["points_per_s"] if b and "points_per_s" in b else None

    out = []
    w = out.append
    w("# Performance")
    w("")
    w("Written by `bench/run_benchmarks.sh` (Google Benchmark program `bench/bench_frontiers.cpp`) on %s."
      % datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"))
    w("Do not edit by hand: run the script again. Times are wall-clock (`UseRealTime`); tests never")
    w("assert times.")
    w("")
    w("Clouds: a tunnel surface (half cylinder of radius 2.5 m over a 5 m floor) on a jittered 0.11 m")
    w("grid, about 1062 points per metre of tunnel and 32 neighbours per point within LNR 0.35 m;")
    w("MPD 0.1 m, T 0.22. The searches are built once per benchmark (their build is its own row);")
    w("the detector then reuses them, as a map that is kept indexed does.")
    w("")
    w("## Throughput, million points per second")
    w("")
    header = "| benchmark | " + " | ".join("%s t=%d" % (size_label(n), t) for n in sizes for t in threads) + " |"
    w(header)
    w("|" + "---|" * (1 + len(sizes) * len(threads)))
    for fam in families:
        cells = []
        for n in sizes:
            for t in threads:
                r = rate(fam, n, t)
                if r is None and t != 1 and rate(fam, n, 1) is not None and fam.startswith(("SearchBuild", "PointCloudMap")):
                    cells.append("(1 thread)")
                else:
                    cells.append(mps(r) if r is not None else "-")
        w("| %s | %s |" % (fam, " | ".join(cells)))
    w("")
    w("`-`: not run (sizes above PCL_FRONTIER_BENCH_MAX_POINTS_SLOW for the KdTreeFLANN and PCL rows,")
    w("above PCL_FRONTIER_BENCH_MAX_POINTS for ours).")
    w("")

    # Ratios.
    ours = "FrontierDetection/cell_hash/neighbour_count"
    kd = "FrontierDetection/kdtree/neighbour_count"
    pcl = "PclBoundary/normal_estimation_omp+boundary_estimation"
    w("## Ratios (same clouds, same run)")
    w("")
    w("FrontierDetection with the neighbour-count filter. `end to end` adds the search build to the")
    w("detection: n / (t_build + t_detect).")
    w("")
    w("| points | threads | CellHash M pts/s | KdTreeFLANN M pts/s | PCL boundary M pts/s | CellHash / KdTree | CellHash / PCL | KdTree / PCL | CellHash end to end / KdTree end to end |")
    w("|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        for t in threads:
            o, k, p = rate(ours, n, t), rate(kd, n, t), rate(pcl, n, t)
            if o is None:
                continue
            def ratio(x, y):
                return "%.1f" % (x / y) if x and y else "-"
            bh = runs.get(("SearchBuild/cell_hash", n, 1))
            bk = runs.get(("SearchBuild/kdtree", n, 1))
            e2e = "-"
            if bh and bk and k:
                eo = n / (bh["seconds"] + n / o)
                ek = n / (bk["seconds"] + n / k)
                e2e = "%.1f" % (eo / ek)
            w("| %s | %d | %s | %s | %s | %s | %s | %s | %s |" % (
                size_label(n), t, mps(o), mps(k) if k else "-", mps(p) if p else "-",
                ratio(o, k), ratio(o, p), ratio(k, p), e2e))
    w("")

    # Incremental.
    w("## IncrementalFrontiers: a 30 k point scan merged into the map")
    w("")
    w("Per iteration: PointCloudMap::insert of the scan (28 m of tunnel, half of it already mapped)")
    w("and IncrementalFrontiers::update (neighbour-count filter). The full recompute column is the")
    w("KdTreeFLANN build plus FrontierDetection over a map of the same size, from the tables above.")
    w("")
    w("| map points | threads | ms per scan | scan points | added per scan | rescored per scan | full recompute with KdTreeFLANN, ms |")
    w("|---|---|---|---|---|---|---|")
    for key, b in sorted(runs.items(), key=lambda kv: (kv[0][0], kv[0][1] or 0, kv[0][2])):
        if key[0] != "IncrementalFrontiers/update_30k_scan":
            continue
        n, t = key[1], key[2]
        full = "-"
        bk = runs.get(("SearchBuild/kdtree", n, 1))
        k = rate(kd, n, t)
        if bk and k:
            full = "%.0f" % (1e3 * (bk["seconds"] + n / k))
        w("| %d | %d | %.1f | %.0f | %.0f | %.0f | %s |" % (
            b.get("map_points", n), t, b["seconds"] * 1e3, b.get("scan_points", 0),
            b.get("added_per_scan", 0), b.get("rescored_per_scan", 0), full))
    w("")

    # Memory.
    for key, b in runs.items():
        if key[0] != "Memory/map+cell_hash+incremental":
            continue
        w("## Memory per map point")
        w("")
        w("Measured on a %d point map (PointXYZ, %d bytes per point themselves), from the classes'"
          % (b.get("map_points", 0), b.get("point_bytes", 16)))
        w("own byte counts (capacity of their arrays):")
        w("")
        w("| part | bytes per point |")
        w("|---|---|")
        w("| PointCloudMap (MPD cell table + chain link) | %.1f |" % b["map_bytes_per_point"])
        w("| CellHash (LNR cells, inside IncrementalFrontiers) | %.1f |" % b["cell_hash_bytes_per_point"])
        w("| IncrementalFrontiers (CellHash + scores + labels + marks) | %.1f |" % b["incremental_bytes_per_point"])
        w("| **total beyond the points** | **%.1f** |" % b["total_bytes_per_point"])
        w("")
        w("A CellHash query scans on average %.0f candidates (the points of the 27 LNR cells around"
          % b["candidates_per_query"])
        w("its cell) to find about 32 neighbours.")
        w("")

    # Bandwidth.
    bw = {k[2] if k[1] is None else k[1]: b for k, b in runs.items() if k[0] == "ReadBandwidth/sum_256MiB"}
    if bw:
        w("## Memory bandwidth")
        w("")
        w("| threads | read bandwidth, GB/s |")
        w("|---|---|")
        for t, b in sorted(bw.items()):
            w("| %d | %.1f |" % (t, b["bytes_per_s"] / 1e9))
        w("")

    if a.notes:
        with open(a.notes) as f:
            w(f.read().rstrip())
        w("")

    if a.callgrind:
        w("## Profile (callgrind, 100 k points, 1 thread, detection only)")
        w("")
        w("`valgrind --tool=callgrind --toggle-collect='*FrontierFilter*applyFilter*'` on")
        w("`FrontierDetection/cell_hash/neighbour_count`; instruction counts (Ir), self cost first:")
        w("")
        w("```")
        with open(a.callgrind) as f:
            lines = [l.rstrip() for l in f if l.strip()]
        w("\n".join(lines[:45]))
        w("```")
        w("")
        if a.callgrind_inclusive:
            w("Inclusive cost:")
            w("")
            w("```")
            with open(a.callgrind_inclusive) as f:
                lines = [l.rstrip() for l in f if l.strip()]
            w("\n".join(lines[:40]))
            w("```")
            w("")

    w("## Machine")
    w("")
    w("Benchmark context: %s CPUs reported, %s MHz, library build type %s." % (
        context.get("num_cpus", "?"), context.get("mhz_per_cpu", "?"), context.get("library_build_type", "?")))
    w("")
    w("```")
    with open(a.compiler) as f:
        w(f.read().rstrip())
    w("```")
    w("")
    w("```")
    with open(a.lscpu) as f:
        w(f.read().rstrip())
    w("```")
    with open(a.out, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
