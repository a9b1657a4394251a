#!/usr/bin/env python3
# pcl_frontier: exploration frontiers on sparse point-cloud maps. SPDX-License-Identifier: BSD-3-Clause
"""How the confidence's parts fall as a point moves a distance d (in units of LNR R) inside a
straight open edge of a uniformly sampled plane (its neighbourhood: the disc of radius R cut by
the line x = d), on a 300 x 300 grid over the disc, scaled as in frontier_confidence.h. The last
column is a candidate part for rim localisation, from the same moments: the edge's distance
estimated as d_hat = x_mean + k sigma_x (k = 4 / (3 pi) / sqrt(1/4 - 16 / (9 pi^2)), exact for a
half disc), scaled to 1 at d = 0 and 0 for the full disc. Run: python3 half_disc_profile.py"""
import math

N = 300
points = [(-1 + 2 * (i + 0.5) / N, -1 + 2 * (j + 0.5) / N) for i in range(N) for j in range(N)]
points = [p for p in points if p[0] ** 2 + p[1] ** 2 <= 1]
half_mean = 4 / (3 * math.pi)
half_var = 0.25 - 16 / (9 * math.pi ** 2)
half_coverage = 4 * math.sqrt(0.25 * half_var)
k = half_mean / math.sqrt(half_var)
print("| d / R | projected | missing_area | anisotropy | mean of the three | rim distance part |")
print("|---|---|---|---|---|---|")
for d in [0, 0.05, 0.1, 0.15, 0.2, 1 / 3.5, 0.4, 0.6, 1.0]:
    s = [p for p in points if p[0] <= d]
    n = len(s)
    mx = sum(p[0] for p in s) / n
    my = sum(p[1] for p in s) / n
    vx = sum((p[0] - mx) ** 2 for p in s) / n
    vy = sum((p[1] - my) ** 2 for p in s) / n
    projected = abs(mx) / half_mean
    missing = (1 - min(1, 4 * math.sqrt(vx * vy))) / (1 - half_coverage)
    anisotropy = (1 - min(vx, vy) / max(vx, vy)) / (1 - half_var / 0.25)
    rim = 1 - (mx + k * math.sqrt(vx)) / (k * 0.5)
    print(f"| {d:.3f} | {projected:.3f} | {missing:.3f} | {anisotropy:.3f} | "
          f"{(projected + missing + anisotropy) / 3:.3f} | {rim:.3f} |")
