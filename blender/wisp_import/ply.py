"""wisp's frame files (frames/frame_NNNNN.ply): binary little-endian PLY with
one element, `vertex`, whose properties are read by name (docs/scene-format.md
lists them; the species and aerosol columns depend on the scene)."""

import numpy as np

# PLY's scalar types and their little-endian numpy codes.
_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "<i2", "int16": "<i2", "ushort": "<u2", "uint16": "<u2",
    "int": "<i4", "int32": "<i4", "uint": "<u4", "uint32": "<u4",
    "float": "<f4", "float32": "<f4", "double": "<f8", "float64": "<f8",
}


class PlyError(ValueError):
    pass


def read_ply(path):
    """The vertex element of the file at `path` as a numpy structured array."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        raise PlyError(f"{path}: not a PLY file")
    header = data[:end].decode("ascii", "replace").splitlines()
    body = end + len(b"end_header\n")
    count = None
    fields = []
    for line in header[1:]:
        words = line.split()
        if not words or words[0] == "comment":
            continue
        if words[0] == "format" and words[1] != "binary_little_endian":
            raise PlyError(f"{path}: {words[1]} PLY; wisp writes binary_little_endian")
        if words[0] == "element":
            if count is not None:
                raise PlyError(f"{path}: more than one element; a wisp frame has only `vertex`")
            if words[1] != "vertex":
                raise PlyError(f"{path}: element {words[1]}; a wisp frame has only `vertex`")
            count = int(words[2])
        elif words[0] == "property":
            if words[1] == "list" or words[1] not in _TYPES:
                raise PlyError(f"{path}: property type {words[1]} is not one wisp writes")
            fields.append((words[2], _TYPES[words[1]]))
    if count is None:
        raise PlyError(f"{path}: no vertex element")
    dtype = np.dtype(fields)
    if len(data) - body < count * dtype.itemsize:
        raise PlyError(f"{path}: cut short: {count} rows need {count * dtype.itemsize} bytes after the header")
    return np.frombuffer(data, dtype=dtype, count=count, offset=body)


def positions(rows):
    """The rows' x, y, z as an (N, 3) float32 array."""
    return np.stack([rows["x"], rows["y"], rows["z"]], axis=1).astype(np.float32)
