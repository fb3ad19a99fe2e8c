#!/usr/bin/env python3
"""Generates scenes/meshes/kettle.obj, the kettle the scenes use as a mesh collider.

The mesh is made here by this script (it is not taken from anywhere) and is
under the project's own licence. Run it from anywhere:

    python3 scripts/make_kettle_obj.py [output path]

The kettle is one closed surface: a squat body of revolution about the y axis
(base at y = 0, 0.30 m wide, 0.25 m tall to the lid's knob) and a curved spout
in the +x direction, joined to the body through a hole cut in its side, so
that every edge joins exactly two triangles and the collider reads it as a
solid. Triangles wind counter-clockwise seen from outside. The script checks
both before it writes, and also checks that the spout clears the body.
"""

import math
import os
import sys

SEGMENTS = 48  # around the y axis; the spout's hole takes two of them

# Body: an ellipse in the (r, y) plane, from the base to the shoulder.
BODY_RADIUS = 0.15   # m, the widest, at the centre's height
BODY_CENTER_Y = 0.09  # m
BODY_HALF_HEIGHT = 0.14  # m, of the ellipse (cut at y = 0 and y = 0.2)
SHOULDER_Y = 0.20  # m

# Spout: a tube along a cubic Bezier curve in the xy plane, from the body's
# widest point (leaving it square, along the normal, so that its first rings
# clear the body) to a tip that points up and out; its cross-section tapers
# from the hole's size to the tip's.
SPOUT_CONTROL = [(BODY_RADIUS, BODY_CENTER_Y), (0.21, BODY_CENTER_Y), (0.19, 0.20), (0.235, 0.24)]
SPOUT_RINGS = 10
SPOUT_TIP_RADIUS = 0.011  # m
MIN_CLEARANCE = 0.003  # m, between the spout and the body, past the joint


def ellipse_point(t):
    return (BODY_RADIUS * math.cos(t), BODY_CENTER_Y + BODY_HALF_HEIGHT * math.sin(t))


def profile():
    """(r, y) from the base's centre to the knob's top, poles included."""
    t_base = math.asin(-BODY_CENTER_Y / BODY_HALF_HEIGHT)
    t_shoulder = math.asin((SHOULDER_Y - BODY_CENTER_Y) / BODY_HALF_HEIGHT)
    points = [(0.0, 0.0)]
    # t = 0 is a sample, so the body is exactly BODY_RADIUS wide and the spout
    # meets a ring there.
    points += [ellipse_point(t_base * (1 - k / 6)) for k in range(6)]
    points += [ellipse_point(t_shoulder * k / 8) for k in range(9)]
    rim_r, rim_y, dome_h = 0.084, 0.203, 0.03  # the lid: a low dome inside a lip
    points += [(rim_r * math.cos(s), rim_y + dome_h * math.sin(s)) for s in (0.0, 0.27, 0.53, 0.80, 1.06, 1.33)]
    points += [(0.012, 0.234), (0.022, 0.238), (0.022, 0.245), (0.015, 0.249), (0.0, 0.25)]  # the knob
    return points


def body_radius_at(y, prof):
    """The body's radius at height y (the largest, where the profile passes y more than once)."""
    radii = [0.0]
    for (r0, y0), (r1, y1) in zip(prof, prof[1:]):
        if y0 == y1 == y:
            radii += [r0, r1]
        elif y0 != y1 and min(y0, y1) <= y <= max(y0, y1):
            radii.append(r0 + (r1 - r0) * (y - y0) / (y1 - y0))
    return max(radii)


def bezier(s):
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = SPOUT_CONTROL
    u = 1 - s
    b = (u * u * u, 3 * u * u * s, 3 * u * s * s, s * s * s)
    return (b[0] * x0 + b[1] * x1 + b[2] * x2 + b[3] * x3, b[0] * y0 + b[1] * y1 + b[2] * y2 + b[3] * y3, 0.0)


def bezier_tangent(s):
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = SPOUT_CONTROL
    u = 1 - s
    dx = 3 * u * u * (x1 - x0) + 6 * u * s * (x2 - x1) + 3 * s * s * (x3 - x2)
    dy = 3 * u * u * (y1 - y0) + 6 * u * s * (y2 - y1) + 3 * s * s * (y3 - y2)
    n = math.hypot(dx, dy)
    return (dx / n, dy / n, 0.0)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


class Mesh:
    def __init__(self):
        self.vertices = []
        self.triangles = []

    def vertex(self, p):
        self.vertices.append(tuple(p))
        return len(self.vertices) - 1

    def quad(self, a, b, c, d):
        self.triangles += [(a, b, c), (a, c, d)]


def build_body(mesh, prof):
    """Rings of the revolved profile; returns ring[i][j] (a pole's ring repeats one index)."""
    rings = []
    for r, y in prof:
        if r == 0.0:
            rings.append([mesh.vertex((0.0, y, 0.0))] * SEGMENTS)
        else:
            rings.append([mesh.vertex((r * math.cos(2 * math.pi * j / SEGMENTS), y,
                                       -r * math.sin(2 * math.pi * j / SEGMENTS))) for j in range(SEGMENTS)])
    return rings


def body_faces(mesh, rings, hole_ring):
    """The body's triangles, less the 2 x 2 quads around (hole_ring, segment 0)."""
    last = len(rings) - 1
    for i in range(last):
        for j in range(SEGMENTS):
            if i in (hole_ring - 1, hole_ring) and j in (SEGMENTS - 1, 0):
                continue
            a, b = rings[i][j], rings[i][(j + 1) % SEGMENTS]
            c, d = rings[i + 1][(j + 1) % SEGMENTS], rings[i + 1][j]
            if i == 0:
                mesh.triangles.append((a, c, d))  # the base's pole: a == b
            elif i + 1 == last:
                mesh.triangles.append((a, b, c))  # the knob's pole: c == d
            else:
                mesh.quad(a, b, c, d)


def hole_loop(rings, h):
    """The hole's boundary, in order around it: three vertices of ring h - 1, one of h, three of h + 1, one of h."""
    w = SEGMENTS - 1
    return [rings[h - 1][w], rings[h - 1][0], rings[h - 1][1], rings[h][1],
            rings[h + 1][1], rings[h + 1][0], rings[h + 1][w], rings[h][w]]


def build_spout(mesh, loop, root):
    """Triangles of a tube from the hole `loop` along the Bezier curve, capped at its tip, and its rings."""
    up = (0.0, 0.0, 1.0)  # the curve lies in the xy plane, so z is normal to it throughout
    t0 = bezier_tangent(0.0)
    u0 = cross(up, t0)
    offsets = [sub(mesh.vertices[v], root) for v in loop]
    angles = [math.atan2(dot(o, up), dot(o, u0)) for o in offsets]
    hole_radius = sum(math.sqrt(dot(o, o)) for o in offsets) / len(offsets)
    rings = [loop]
    for k in range(1, SPOUT_RINGS + 1):
        s = k / SPOUT_RINGS
        c, t = bezier(s), bezier_tangent(s)
        u = cross(up, t)
        radius = hole_radius + (SPOUT_TIP_RADIUS - hole_radius) * s
        rings.append([mesh.vertex(tuple(c[i] + radius * (math.cos(a) * u[i] + math.sin(a) * up[i]) for i in range(3)))
                      for a in angles])
    tris = []
    n = len(loop)
    for k in range(SPOUT_RINGS):
        for m in range(n):
            a, b = rings[k][m], rings[k][(m + 1) % n]
            c, d = rings[k + 1][(m + 1) % n], rings[k + 1][m]
            tris += [(a, b, c), (a, c, d)]
    tip = mesh.vertex(bezier(1.0))
    tris += [(rings[-1][m], rings[-1][(m + 1) % n], tip) for m in range(n)]
    return tris, rings


def check_rings_advance(mesh, rings):
    """Each ring wholly ahead of the last one's plane, so a tight bend cannot fold the tube into itself."""
    for k in range(1, len(rings) - 1):
        c, t = bezier(k / SPOUT_RINGS), bezier_tangent(k / SPOUT_RINGS)
        if min(dot(sub(mesh.vertices[v], c), t) for v in rings[k + 1]) <= 0:
            sys.exit(f"the spout folds at ring {k}: bend it less or give it more rings")


def directed_edges(tris):
    edges = {}
    for t in tris:
        for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            edges[e] = edges.get(e, 0) + 1
    return edges


def signed_volume(mesh):
    v = mesh.vertices
    return sum(dot(v[a], cross(v[b], v[c])) for a, b, c in mesh.triangles) / 6


def compact(mesh):
    """Drops vertices no triangle uses (the hole's centre) and renumbers."""
    used = sorted({i for t in mesh.triangles for i in t})
    new = {old: k for k, old in enumerate(used)}
    mesh.vertices = [mesh.vertices[i] for i in used]
    mesh.triangles = [tuple(new[i] for i in t) for t in mesh.triangles]


def check_closed(mesh):
    edges = directed_edges(mesh.triangles)
    for (a, b), count in edges.items():
        if count != 1 or edges.get((b, a)) != 1:
            sys.exit(f"edge {a}-{b} is not shared by exactly two consistently wound triangles")
    if signed_volume(mesh) <= 0:
        sys.exit("the triangles wind inward")
    for t in mesh.triangles:
        v = [mesh.vertices[i] for i in t]
        n = cross(sub(v[1], v[0]), sub(v[2], v[0]))
        if dot(n, n) <= 1e-18:
            sys.exit(f"triangle {t} has no area")


def check_clearance(spout_points, prof):
    """Past the joint, the spout must stay outside the body (a tube through it would not be one surface)."""
    for x, y, z in spout_points:
        gap = math.hypot(x, z) - body_radius_at(y, prof)
        if gap < MIN_CLEARANCE:
            sys.exit(f"the spout passes {gap:.4f} m from the body at y = {y:.3f}")


def write_obj(mesh, path):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="\n") as f:
        f.write("# kettle.obj: made by scripts/make_kettle_obj.py (the project's own licence)\n")
        f.write(f"# {len(mesh.vertices)} vertices, {len(mesh.triangles)} triangles, metres; closed, "
                "counter-clockwise seen from outside\n")
        f.write("o kettle\n")
        for x, y, z in mesh.vertices:
            f.write(f"v {x:.6f} {y:.6f} {z:.6f}\n")
        for a, b, c in mesh.triangles:
            f.write(f"f {a + 1} {b + 1} {c + 1}\n")


def bounds(mesh):
    return [min(v[i] for v in mesh.vertices) for i in range(3)], [max(v[i] for v in mesh.vertices) for i in range(3)]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "scenes", "meshes", "kettle.obj")
    prof = profile()
    hole = next(i for i, (r, y) in enumerate(prof) if r == BODY_RADIUS)
    mesh = Mesh()
    rings = build_body(mesh, prof)
    body_faces(mesh, rings, hole)
    spout, spout_rings = build_spout(mesh, hole_loop(rings, hole), mesh.vertices[rings[hole][0]])
    check_rings_advance(mesh, spout_rings)
    check_clearance([mesh.vertices[i] for ring in spout_rings[1:] for i in ring], prof)
    # The spout's first ring is the hole's edge: wound against the body's use of it.
    if (spout[0][0], spout[0][1]) in directed_edges(mesh.triangles):
        spout = [(a, c, b) for a, b, c in spout]
    mesh.triangles += spout
    if signed_volume(mesh) < 0:
        mesh.triangles = [(a, c, b) for a, b, c in mesh.triangles]
    compact(mesh)
    check_closed(mesh)
    write_obj(mesh, out)
    lo, hi = bounds(mesh)
    tip, direction = bezier(1.0), bezier_tangent(1.0)
    print(f"{os.path.normpath(out)}: {len(mesh.triangles)} triangles, {len(mesh.vertices)} vertices, "
          f"volume {signed_volume(mesh) * 1e3:.3f} L")
    print(f"bounds ({lo[0]:.4f}, {lo[1]:.4f}, {lo[2]:.4f}) .. ({hi[0]:.4f}, {hi[1]:.4f}, {hi[2]:.4f}) m")
    print(f"spout tip ({tip[0]:.3f}, {tip[1]:.3f}, {tip[2]:.3f}) m, "
          f"pointing ({direction[0]:.3f}, {direction[1]:.3f}, 0)")


if __name__ == "__main__":
    main()
