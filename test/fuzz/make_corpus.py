#!/usr/bin/env python3
"""Writes the fuzzer's seed corpus, test/fuzz_corpus/: small valid PCD files (PCD v0.7) that
pcl_frontier_detect accepts, one per way a map can be stored. Each is a 6 x 6 grid at 0.1 m
(the default MPD) in z = 0, so that the detector finds its border. Run from anywhere:
    python3 test/fuzz/make_corpus.py
binary_compressed uses LZF literal runs only (valid LZF that PCL's lzfDecompress reads)."""
import math
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fuzz_corpus")
N = 6
H = 0.1
GRID = [(i * H, j * H, 0.0) for j in range(N) for i in range(N)]


def header(fields, sizes, types, counts, width, height, data, viewpoint="0 0 0 1 0 0 0"):
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
            f"FIELDS {' '.join(fields)}\nSIZE {' '.join(map(str, sizes))}\n"
            f"TYPE {' '.join(types)}\nCOUNT {' '.join(map(str, counts))}\n"
            f"WIDTH {width}\nHEIGHT {height}\nVIEWPOINT {viewpoint}\n"
            f"POINTS {width * height}\nDATA {data}\n").encode()


def lzf_literal(raw):
    out = bytearray()
    for k in range(0, len(raw), 32):
        chunk = raw[k:k + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def write(name, content):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(content)


def main():
    os.makedirs(OUT, exist_ok=True)
    # ascii, x y z float.
    body = "".join(f"{x:.3f} {y:.3f} {z:.3f}\n" for x, y, z in GRID).encode()
    write("ascii_xyz.pcd", header("x y z".split(), [4] * 3, "F F F".split(), [1] * 3,
                                  len(GRID), 1, "ascii") + body)
    # binary, x y z intensity (an extra field the CLI carries through).
    body = b"".join(struct.pack("<4f", x, y, z, float(k)) for k, (x, y, z) in enumerate(GRID))
    write("binary_xyzi.pcd", header("x y z intensity".split(), [4] * 4, "F F F F".split(),
                                    [1] * 4, len(GRID), 1, "binary") + body)
    # binary_compressed, x y z: the fields one after the other (structure of arrays), LZF.
    raw = b"".join(struct.pack(f"<{len(GRID)}f", *[p[a] for p in GRID]) for a in range(3))
    packed = lzf_literal(raw)
    write("binary_compressed_xyz.pcd",
          header("x y z".split(), [4] * 3, "F F F".split(), [1] * 3, len(GRID), 1,
                 "binary_compressed") + struct.pack("<II", len(packed), len(raw)) + packed)
    # organized 6 x 6, binary, with a hole (NaN) in the middle, as a depth sensor gives.
    pts = [(math.nan,) * 3 if (i, j) in ((2, 2), (2, 3)) else (i * H, j * H, 0.0)
           for j in range(N) for i in range(N)]
    body = b"".join(struct.pack("<3f", *p) for p in pts)
    write("organized_holes.pcd", header("x y z".split(), [4] * 3, "F F F".split(), [1] * 3,
                                        N, N, "binary") + body)
    # double x y z (SIZE 8) at UTM-scale coordinates, binary, with an rgb-like uint32 field.
    e0, n0 = 512345.25, 4212345.75
    body = b"".join(struct.pack("<3dI", e0 + x, n0 + y, 100.0 + z, 0x808080) for x, y, z in GRID)
    write("binary_double_utm.pcd", header("x y z rgb".split(), [8, 8, 8, 4], "F F F U".split(),
                                          [1] * 4, len(GRID), 1, "binary") + body)


if __name__ == "__main__":
    main()
