"""A frame file's columns read with NumPy alone, so that the tests compare
the module's arrays with the file's bytes, not with the module's own reader."""

import numpy as np

_TYPES = {"float": "<f4", "uint": "<u4", "uchar": "u1"}


def read_ply(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    names, types, rows = [], [], 0
    for line in data[:end].decode("ascii").splitlines():
        parts = line.split()
        if parts[:1] == ["element"]:
            rows = int(parts[2])
        elif parts[:1] == ["property"]:
            types.append(_TYPES[parts[1]])
            names.append(parts[2])
    table = np.frombuffer(data, dtype=np.dtype(list(zip(names, types))), count=rows, offset=end)
    return {n: table[n] for n in names}
