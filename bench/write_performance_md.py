#!/usr/bin/env python3
"""Write doc/performance.md from the Google Benchmark JSON of pcl_frontier_bench.

Every figure in the tables is read from the JSON of the run (or derived from it, as stated next
to the table); the machine section is the output of lscpu and the compiler's --version.
"""
import argparse
import datetime
import json
import re


def iterations(path):
    """The iteration runs of a Google Benchmark JSON file, each with its family (the name
    without its arguments), its arguments and its times in seconds; and the file's context."""
    with open(path) as f:
        data = json.load(f)
    out = []
    for b in data["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        parts = b["run_name"].split("/")
        family = "/".join(p for p in parts if ":" not in p and p not in ("process_time", "real_time", "manual_time"))
        args = {}
        for p in parts:
            m = re.match(r"^([a-z_]+):(\d+(?:\.\d+)?)$", p)
            if m and m.group(1) not in ("min_time", "iterations", "real_time"):
                args[m.group(1)] = int(float(m.group(2)))
        unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
        b["seconds"] = b["real_time"] * unit
        b["cpu_seconds"] = b["cpu_time"] * unit
        out.append((family, args, b))
    return data.get("context", {}), out


def parse(path):
    context, runs = iterations(path)
    return context, {(family, args.get("points", args.get("map_points")), args.get("threads", 1)): b
                     for family, args, b in runs}


def write_repeat(w, path):
    """The issue's target rows run again as repetitions (each a fresh search, warm-up and timed
    calls): the median and the range of their rates, since one run moves with the VM's speed."""
    reps = {}
    for family, args, b in iterations(path)[1]:
        points, threads = args["points"], args.get("threads", 1)
        cpu = points / b["cpu_seconds"] * threads
        wall = points / b["seconds"]
        reps.setdefault((family, points, threads), []).append((cpu, wall))
    if not reps:
        return
    w("## The detection target, repeated")
    w("")
    w("The issue's target row (CellHash, neighbour-count filter, 2 M points, 2 threads) and the same")
    w("with the block-wise loop held to SSE2, each run as %d repetitions after the main run (each a"
      % max(len(v) for v in reps.values()))
    w("fresh search, warm-up call and timed calls): median and range, million points per second.")
    w("")
    w("| benchmark | points | threads | repetitions | CPU-time rate, median (min - max) | wall-clock rate, median (min - max) |")
    w("|---|---|---|---|---|---|")

    def median(values):
        v = sorted(values)
        return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])

    for (family, points, threads), values in sorted(reps.items()):
        cpu = [c for c, _ in values]
        wall = [x for _, x in values]
        w("| %s | %s | %d | %d | %s (%s - %s) | %s (%s - %s) |" % (
            family, size_label(points), threads, len(values),
            mps(median(cpu)), mps(min(cpu)), mps(max(cpu)),
            mps(median(wall)), mps(min(wall)), mps(max(wall))))
    w("")


def write_default(w, runs, when=None):
    """The Default/* rows: what a user meets, a fresh object constructed as in the README (no
    search set), its first call and a repeated call by the wall clock, beside the OpenMP loop of
    KdTreeFLANN radius searches in the same run. Returns whether there were any."""
    rows = sorted((k for k in runs if k[0].startswith("Default/") and k[1]),
                  key=lambda k: (k[0], k[1], k[2]))
    if not rows:
        return False
    w("## What a user meets: the default construction, wall clock")
    w("")
    if when:
        w(when)
        w("")
    w("A fresh FrontierDetection with the neighbour-count filter, constructed as in the README with")
    w("no search set (it builds its CellHash inside the first `filter()` call), and a fresh")
    w("MeanVectorEstimation (no search set, `compute()`), each timed by the wall clock on its first")
    w("call and on a second call on the same map. Beside them, in the same run and on the same")
    w("cloud, an OpenMP loop of KdTreeFLANN radius searches (LNR) over every point, the tree built")
    w("beforehand and not timed. Means over the iterations; each iteration a fresh object.")
    w("This is the figure a user meets: the first call on a new map, then the repeated call when")
    w("the same map is searched again. The CPU-time rates of the other tables are the steady")
    w("state with the cores to itself.")
    w("")
    w("| benchmark | points | threads | first call, ms | repeated call, ms | KdTreeFLANN loop, ms | loop / first call | loop / repeated call |")
    w("|---|---|---|---|---|---|---|---|")
    for k in rows:
        b = runs[k]
        w("| %s | %s | %d | %.1f | %.1f | %.0f | %.1f | %.1f |" % (
            k[0], size_label(k[1]), k[2], b["first_call_ms"], b["repeat_call_ms"],
            b["kdtree_loop_ms"], b["first_call_x_loop"], b["repeat_call_x_loop"]))
    w("")
    return True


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
    ap.add_argument("--callgrind-log")
    ap.add_argument("--callgrind-kdtree-log")
    ap.add_argument("--callgrind-bench", help="benchmark JSON of the CellHash callgrind run "
                                              "(its iterations: the calls to divide by)")
    ap.add_argument("--callgrind-kdtree-bench", help="the same for the KdTreeFLANN run")
    ap.add_argument("--out", required=True)
    ap.add_argument("--load", help="file with the load average before and after the run")
    ap.add_argument("--rates", choices=["cpu", "wall"], default="cpu")
    ap.add_argument("--repeat", help="JSON of the repeated run of the issue's target rows "
                                     "(--benchmark_repetitions)")
    ap.add_argument("--default-only", action="store_true",
                    help="write only the default-construction section (from --json) to --out")
    ap.add_argument("--default-when", help="a line saying when and at what load the "
                                           "default-construction rows were measured")
    a = ap.parse_args()
    context, runs = parse(a.json)
    if a.default_only:
        section = []
        write_default(section.append, runs, a.default_when)
        with open(a.out, "w") as f:
            f.write("\n".join(section) + "\n")
        return

    sizes = sorted({k[1] for k in runs if k[1] and not k[0].startswith(("Incremental", "Memory"))})
    threads = sorted({k[2] for k in runs if not k[0].startswith(("ReadBandwidth",))})
    families = []
    for k in runs:
        if k[0] not in families and "points_per_s" in runs[k] and not k[0].startswith("Default/"):
            families.append(k[0])

    def wall_rate(family, n, t):
        b = runs.get((family, n, t))
        return b["points_per_s"] if b and "points_per_s" in b else None

    def cpu_rate(family, n, t):
        """Points per second of process CPU time, times the thread count: what the run would
        reach with its threads' cores to itself (the machine may be shared)."""
        b = runs.get((family, n, t))
        if not b or "points" not in b or b["cpu_seconds"] <= 0:
            return None
        return b["points"] / b["cpu_seconds"] * t

    rate = cpu_rate if a.rates == "cpu" else wall_rate

    out = []
    w = out.append
    w("# Performance")
    w("")
    w("Written by `bench/run_benchmarks.sh` (Google Benchmark program `bench/bench_frontiers.cpp`) on %s."
      % datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"))
    w("One run, formatted by bench/write_performance_md.py; its raw results are in bench/results/. Tests")
    w("never assert times. Google Benchmark warns that Debian builds its own library as DEBUG; that")
    w("concerns the harness only, our code is built Release (-O3, no -march flags).")
    w("")
    w("Clouds: a tunnel surface (half cylinder of radius 2.5 m over a 5 m floor) on a jittered 0.11 m")
    w("grid, about 1062 points per metre of tunnel and 32 neighbours per point within LNR 0.35 m;")
    w("MPD 0.1 m, T 0.22. The searches are built once per benchmark (their build is its own row);")
    w("the detector then reuses them, as a map that is kept indexed does.")
    w("")
    # The load before and after (--load) stays in bench/results/ beside the raw results.
    if a.rates == "cpu":
        w("The rates below are points per second of the process's own CPU time, times the thread")
        w("count (`MeasureProcessCPUTime`): what the run reaches with its cores to itself. The")
        w("wall-clock rates are in the last table.")
    else:
        w("Rates are points per wall-clock second.")
    w("")
    write_default(w, runs)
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
    if a.rates == "cpu":
        w("Wall-clock rates of the same runs (million points per second):")
        w("")
        w(header)
        w("|" + "---|" * (1 + len(sizes) * len(threads)))
        for fam in families:
            cells = [mps(wall_rate(fam, n, t)) if wall_rate(fam, n, t) is not None else "-"
                     for n in sizes for t in threads]
            w("| %s | %s |" % (fam, " | ".join(cells)))
        w("")

    # The first call on a fresh detector.
    first = [(n, t, runs[(f, n, t)]) for (f, n, t) in sorted(k for k in runs if k[1] is not None)
             if f == "FrontierDetection/cell_hash/neighbour_count" and "first_call_ms" in runs[(f, n, t)]]
    if first:
        w("Every detection, estimation and PCL rate above is a steady state: the benchmark calls the")
        w("class once before it times it. That first call writes the output arrays (the scores, 20")
        w("bytes per point) for the first time, a page fault per 4 KiB page (`Memory/first_touch_4KiB_page`")
        w("below), which the later calls reuse. FrontierDetection with CellHash and the neighbour-count")
        w("filter, first call against a timed call, wall ms:")
        w("")
        w("| points | threads | first call | timed call | page faults per timed call |")
        w("|---|---|---|---|---|")
        for n, t, b in first:
            w("| %s | %d | %.1f | %.1f | %.1f |" % (size_label(n), t, b["first_call_ms"], b["seconds"] * 1e3,
                                               b.get("page_faults_per_call", float("nan"))))
        w("")

    # Ratios.
    ours = "FrontierDetection/cell_hash/neighbour_count"
    kd = "FrontierDetection/kdtree/neighbour_count"
    pcl = "PclBoundary/normal_estimation_omp+boundary_estimation"
    if a.repeat:
        write_repeat(w, a.repeat)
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
            bh = rate("SearchBuild/cell_hash", n, 1)
            bk = rate("SearchBuild/kdtree", n, 1)
            e2e = "-"
            if bh and bk and k:
                eo = n / (n / bh + n / o)
                ek = n / (n / bk + n / k)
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
    w("| map points | threads | ms per scan (process CPU / threads; wall) | wall ms per scan, median / largest | scan points | added per scan | rescored per scan | page faults per scan | full recompute with KdTreeFLANN, ms |")
    w("|---|---|---|---|---|---|---|---|---|")
    for key, b in sorted(runs.items(), key=lambda kv: (kv[0][0], kv[0][1] or 0, kv[0][2])):
        if key[0] != "IncrementalFrontiers/update_30k_scan":
            continue
        n, t = key[1], key[2]
        full = "-"
        for m in sorted(sizes, reverse=True):
            bk = rate("SearchBuild/kdtree", m, 1)
            k = rate(kd, m, t)
            if bk and k:
                full = "%.0f" % (1e3 * (n / bk + n / k))
                if m != n:
                    full += " (at the %s rates)" % size_label(m)
                break
        seconds = b["cpu_seconds"] / t if a.rates == "cpu" else b["seconds"]
        faults = "%.0f" % b["page_faults_per_scan"] if "page_faults_per_scan" in b else "-"
        spread = ("%.1f / %.1f" % (b["scan_ms_median"], b["scan_ms_max"])
                  if "scan_ms_median" in b else "-")
        w("| %d | %d | %.1f (wall %.1f) | %s | %.0f | %.0f | %.0f | %s | %s |" % (
            b.get("map_points", n), t, seconds * 1e3, b["seconds"] * 1e3, spread,
            b.get("scan_points", 0), b.get("added_per_scan", 0), b.get("rescored_per_scan", 0),
            faults, full))
    w("")
    touch = [b["us_per_page"] for k, b in runs.items()
             if k[0] == "Memory/first_touch_4KiB_page" and "us_per_page" in b]
    faulted = [(k[2], b["page_faults_per_scan"]) for k, b in sorted(runs.items(), key=lambda kv: kv[0][2] or 0)
               if k[0] == "IncrementalFrontiers/update_30k_scan" and "page_faults_per_scan" in b]
    if touch and faulted:
        w("Page faults per scan: the process's minor faults (first writes to pages of fresh memory)")
        w("over the timed scans, divided by their number. A first write to a 4 KiB page costs")
        w("%.1f us on this machine (`Memory/first_touch_4KiB_page`: 64 MiB allocated, one byte" % touch[0])
        w("written per page), so the faults take about %s ms of a scan (%s)." % (
            " and ".join("%.1f" % (f * touch[0] / 1e3) for _, f in faulted),
            ", ".join("%d thread%s" % (t, "" if t == 1 else "s") for t, _ in faulted)))
        w("")

    # Memory.
    for key, b in runs.items():
        if key[0] != "Memory/map+cell_hash+incremental":
            continue
        w("## Memory per map point")
        w("")
        w("Measured on a %d point map (PointXYZ, %d bytes per point themselves), from the classes'"
          % (b.get("map_points", 0), b.get("point_bytes", 16)))
        w("own byte counts: the capacity of their std::vector arrays, and for the GrowingArray ones")
        w("(CellHash's entries, IncrementalFrontiers' scores) the pages written, since their capacity")
        w("beyond those is address space that no page backs:")
        w("")
        grown = None
        for k2, b2 in runs.items():
            if k2[0] == "IncrementalFrontiers/update_30k_scan" and "bytes_per_point" in b2:
                grown = b2
        if grown:
            w("The first column: the map inserted at once and indexed by IncrementalFrontiers' first")
            w("update (the CellHash is then built exactly). The second: the %d point map of the" % grown.get("map_points", 0))
            w("incremental benchmark above, after its %d scans merged one by one (the CellHash grown in" % grown.get("iterations", 0))
            w("place). The cell tables are power-of-two sized, so these figures move by up to a factor 2")
            w("with the number of cells.")
        w("")
        w("| part | bytes per point, built at once | after growth by scans |")
        w("|---|---|---|")
        g = (lambda f: "%.1f" % grown[f]) if grown else (lambda f: "-")
        w("| PointCloudMap (4 MPD cell table + chain link) | %.1f | %s |" % (b["map_bytes_per_point"], g("map_bytes_per_point")))
        w("| CellHash (2 LNR cells, inside IncrementalFrontiers) | %.1f | %s |" % (b["cell_hash_bytes_per_point"], g("cell_hash_bytes_per_point")))
        inc = "%.1f" % (grown["bytes_per_point"] - grown["map_bytes_per_point"]) if grown else "-"
        w("| IncrementalFrontiers (CellHash + scores + labels + marks) | %.1f | %s |" % (b["incremental_bytes_per_point"], inc))
        w("| **total beyond the points** | **%.1f** | **%s** |" % (b["total_bytes_per_point"], g("bytes_per_point")))
        w("")
        if "queries_per_block_lnr_cells" in b:
            w("The block path's candidates, sampled over 20000 queries of this map (a query has %.1f"
              % b["neighbours_per_query"])
            w("neighbours within LNR):")
            w("")
            w("| cell size | queries per block | points in the 27 cells around the block | of them within LNR of the block's box |")
            w("|---|---|---|---|")
            w("| 1 LNR | %.1f | %.0f | %.0f |" % (b["queries_per_block_lnr_cells"], b["candidates_per_query_lnr_cells"],
                                               b["reachable_per_query_lnr_cells"]))
            w("| 2 LNR (IncrementalFrontiers, the CLI) | %.1f | %.0f | %.0f |" % (
                b["queries_per_block"], b["candidates_per_query"], b["reachable_per_query"]))
        elif "reachable_per_query" in b:
            w("The 27 LNR cells around a query's cell hold on average %.0f points; the block path keeps"
              % b["candidates_per_query"])
            w("the %.0f of them within LNR of the bounding box of the block's queries, and a query has"
              % b["reachable_per_query"])
            w("%.1f neighbours (sampled over 20000 queries of this map)." % b["neighbours_per_query"])
        else:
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
        # The traffic the detection cannot avoid, per map point (PointXYZ map):
        # the query point read (16 B), its CellHash entry read once (16 B; the 27-cell
        # neighbourhood of a block stays in cache while neighbouring blocks run), the FrontierScore
        # written (20 B, plus 20 B read for ownership), the label written and read back (2 B).
        traffic = 16 + 16 + 40 + 2
        t_max = max(bw)
        bound = bw[t_max]["bytes_per_s"] / traffic
        best = None
        for n in sorted(sizes, reverse=True):
            r = rate(ours, n, t_max)
            if r:
                best = (n, r)
                break
        w("Bandwidth bound of FrontierDetection: about %d bytes of unavoidable memory traffic per point"
          % traffic)
        w("(query point 16, CellHash entry 16, FrontierScore written 20 + 20 read for ownership, label 2),")
        w("so %d threads could stream at most %.0f M points/s." % (t_max, bound / 1e6))
        if best:
            w("The CellHash detection with the neighbour-count filter runs at %.1f M points/s on %s points,"
              % (best[1] / 1e6, size_label(best[0])))
            w("%.0f %% of that bound: it is bound by computation, not by memory bandwidth." % (100.0 * best[1] / bound))
        w("")

    if a.notes:
        with open(a.notes) as f:
            w(f.read().rstrip())
        w("")

    if a.callgrind:
        w("## Profile (callgrind, 100 k points, 1 thread, detection only)")
        w("")
        w("`valgrind --tool=callgrind --toggle-collect='pcl_frontier::FrontierFilter<pcl::PointXYZ>::applyFilter(*'` on")
        w("`FrontierDetection/cell_hash/neighbour_count`; instruction counts (Ir), self cost first:")
        w("")
        def collected(path):
            if not path:
                return None
            try:
                with open(path) as f:
                    for line in f:
                        m = re.search(r"Collected : (\d+)", line)
                        if m:
                            return int(m.group(1))
            except OSError:
                return None
            return None
        def calls(path):
            """filter() calls under callgrind: the benchmark's warm-up call and its iterations."""
            if not path:
                return None
            try:
                with open(path) as f:
                    runs = [b for b in json.load(f)["benchmarks"]
                            if b.get("run_type", "iteration") == "iteration"]
            except (OSError, ValueError, KeyError):
                return None
            return 1 + sum(int(b["iterations"]) for b in runs) if runs else None
        ih, ik = collected(a.callgrind_log), collected(a.callgrind_kdtree_log)
        ch, ck = calls(a.callgrind_bench), calls(a.callgrind_kdtree_bench)
        if ih and ch and (ck or not ik):
            w("Instructions per point and per filter() call (the whole detection; the warm-up call and")
            w("the timed ones counted, %d and %d calls), independent of the load of the machine:"
              % (ch, ck or 0))
            w("CellHash %.0f%s." % (ih / 1e5 / ch, (", KdTreeFLANN %.0f (%.1f times as many)"
                                                   % (ik / 1e5 / ck, (ik / ck) / (ih / ch))) if ik else ""))
            w("")
        elif ih:
            w("Instructions per point of the whole detection, all the filter() calls of the run together")
            w("(the warm-up call and the timed ones), independent of the load of the machine:")
            w("CellHash %.0f%s." % (ih / 1e5, (", KdTreeFLANN %.0f (%.1f times as many)"
                                              % (ik / 1e5, ik / ih)) if ik else ""))
            w("")
        w("```")
        def functions(path, count):
            with open(path) as f:
                lines = [l.rstrip() for l in f if l.strip()]
            for k, l in enumerate(lines):
                if "PROGRAM TOTALS" in l:
                    lines = lines[k:]
                    break
            return "\n".join(l[:150] for l in lines if not l.startswith("---") and "file:function" not in l and l.strip() != "Ir")[:6000].split("\n")[:count]
        w("\n".join(functions(a.callgrind, 14)))
        w("```")
        w("")
        if a.callgrind_inclusive:
            w("Inclusive cost:")
            w("")
            w("```")
            w("\n".join(functions(a.callgrind_inclusive, 14)))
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
