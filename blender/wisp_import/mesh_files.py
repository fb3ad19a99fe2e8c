"""The mesh files a `mesh` collider names: Wavefront OBJ (`v` and `f`,
polygons kept as they are) and STL, binary or ASCII. wisp's own readers are
strict and have already accepted the file when the run was made, so these
only read what those accept."""

import struct


def read_obj(path):
    verts, faces = [], []
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] == "v":
                verts.append(tuple(float(w) for w in words[1:4]))
            elif words[0] == "f":
                # "i", "i/t", "i//n", "i/t/n"; negative indices count from the end.
                idx = [int(w.split("/")[0]) for w in words[1:]]
                faces.append(tuple(i - 1 if i > 0 else len(verts) + i for i in idx))
    return verts, faces


def read_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    # A binary STL's size follows from its triangle count; an ASCII one starts with "solid".
    if len(data) >= 84 and len(data) == 84 + 50 * struct.unpack_from("<I", data, 80)[0]:
        n = struct.unpack_from("<I", data, 80)[0]
        verts = []
        for t in range(n):
            v = struct.unpack_from("<9f", data, 84 + 50 * t + 12)
            verts += [v[0:3], v[3:6], v[6:9]]
    else:
        verts = []
        for line in data.decode("ascii", "replace").splitlines():
            words = line.split()
            if words[:1] == ["vertex"]:
                verts.append(tuple(float(w) for w in words[1:4]))
    faces = [(i, i + 1, i + 2) for i in range(0, len(verts) - 2, 3)]
    return verts, faces


def read_mesh(path):
    return read_stl(path) if path.lower().endswith(".stl") else read_obj(path)
