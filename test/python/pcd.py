"""Binary PCD files to and from numpy, for the tests and the benchmark (the fields the
project's CLIs write: F, U and I values, PCL's padding fields included)."""

import numpy as np

_TYPES = {("F", 4): "<f4", ("F", 8): "<f8", ("U", 4): "<u4", ("U", 1): "u1", ("I", 4): "<i4"}


def write_xyz(path, points):
    """Write an (N, 3) array as a binary PCD of float32 x y z (NaN rows kept)."""
    points = np.ascontiguousarray(points, dtype=np.float32)
    header = (
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
        "TYPE F F F\nCOUNT 1 1 1\nWIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\n"
        "DATA binary\n"
    ).format(n=len(points))
    with open(path, "wb") as out:
        out.write(header.encode("ascii"))
        out.write(points.tobytes())


def read(path):
    """A binary PCD file as a structured array named by its FIELDS."""
    with open(path, "rb") as f:
        data = f.read()
    header = {}
    offset = 0
    while True:
        end = data.index(b"\n", offset)
        line = data[offset:end].decode("ascii").strip()
        offset = end + 1
        if line.startswith("#") or not line:
            continue
        key, *values = line.split()
        header[key] = values
        if key == "DATA":
            break
    if header["DATA"] != ["binary"]:
        raise ValueError("only binary PCD files are read here, got DATA %s" % header["DATA"])
    fields = []
    for k, (name, kind, size, count) in enumerate(
        zip(header["FIELDS"], header["TYPE"], header["SIZE"], header["COUNT"])
    ):
        # PCL names its padding "_", perhaps more than once.
        name = "_padding%d" % k if name == "_" else name
        shape = () if count == "1" else (int(count),)
        fields.append((name, _TYPES[(kind, int(size))], shape))
    dtype = np.dtype(fields)
    count = int(header["POINTS"][0])
    return np.frombuffer(data, dtype=dtype, count=count, offset=offset)
