"""Collider shapes (docs/scene-format.md, "Collider shapes") as Blender
meshes of the same size, placement and rotation, in wisp's coordinates.

Each shape is made in its own frame (axis along y, middle at the origin),
then placed by its scale, rotation and center, as wisp places it. Primitives
are made directly; combinations (union, intersection, difference, shell) are
made from their children with Blender's exact Boolean and Solidify
modifiers, whose result is kept as a plain mesh."""

import math

import bmesh
import bpy
from mathutils import Euler, Matrix, Quaternion, Vector

from . import mesh_files

SEGMENTS = 48  # around an axis of revolution
RINGS = 24     # from pole to pole of a sphere


class ShapeError(ValueError):
    pass


def rotation(rot):
    """A scene rotation object as a quaternion (the resolved scene writes
    `quaternion` [w, x, y, z]; `axis`/`angle` and `euler` are read too)."""
    if not rot:
        return Quaternion()
    if "quaternion" in rot:
        return Quaternion(rot["quaternion"]).normalized()
    if "axis" in rot:
        return Quaternion(Vector(rot["axis"]).normalized(), math.radians(rot["angle"]))
    # About the fixed x, then y, then z axes: Blender's XYZ Euler order.
    return Euler([math.radians(a) for a in rot["euler"]], "XYZ").to_quaternion()


def placement(shape):
    """The matrix that places a shape's own frame in its parent's."""
    origin = shape.get("point" if shape["type"] == "plane" else "center", (0, 0, 0))
    return (Matrix.Translation(Vector(origin)) @ rotation(shape.get("rotation")).to_matrix().to_4x4()
            @ Matrix.Scale(shape.get("scale", 1.0), 4))


def _lathe(bm, profile, closed=False):
    """Revolves a profile of (radius, y) points about the y axis. An open
    profile starts and ends on the axis (radius 0: a pole); a closed one is a
    loop (a torus's section)."""
    rings = []
    for r, y in profile:
        if r <= 0:
            rings.append([bm.verts.new((0, y, 0))])
        else:
            rings.append([bm.verts.new((r * math.cos(2 * math.pi * i / SEGMENTS), y,
                                        -r * math.sin(2 * math.pi * i / SEGMENTS))) for i in range(SEGMENTS)])
    pairs = list(zip(rings, rings[1:])) + ([(rings[-1], rings[0])] if closed else [])
    for a, b in pairs:
        for i in range(SEGMENTS):
            j = (i + 1) % SEGMENTS
            if len(a) == 1:
                bm.faces.new((a[0], b[j], b[i]))
            elif len(b) == 1:
                bm.faces.new((a[i], a[j], b[0]))
            else:
                bm.faces.new((a[i], a[j], b[j], b[i]))


def _arc(r, y0, a0, a1, n):
    """n + 1 points of the circle of radius r about (0, y0), from angle a0
    to a1 (0 = the equator, pi/2 = the top pole)."""
    return [(r * math.cos(a0 + (a1 - a0) * k / n), y0 + r * math.sin(a0 + (a1 - a0) * k / n)) for k in range(n + 1)]


def _primitive(bm, shape, ctx):
    t = shape["type"]
    if t == "box":
        bmesh.ops.create_cube(bm, size=1.0)
        bmesh.ops.scale(bm, vec=Vector(shape["size"]), verts=bm.verts)
    elif t == "sphere":
        _lathe(bm, _arc(shape["radius"], 0, -math.pi / 2, math.pi / 2, RINGS))
    elif t == "capsule":
        r, h = shape["radius"], shape["height"]
        half = RINGS // 2
        _lathe(bm, _arc(r, -h / 2, -math.pi / 2, 0, half) + _arc(r, h / 2, 0, math.pi / 2, half))
    elif t == "cylinder":
        r, h = shape["radius"], shape["height"]
        if shape.get("capped", True):
            _lathe(bm, [(0, -h / 2), (r, -h / 2), (r, h / 2), (0, h / 2)])
        else:  # an open tube: its wall is `thickness` thick inside the radius
            ri = max(r - shape["thickness"], 1e-6)
            _lathe(bm, [(ri, -h / 2), (r, -h / 2), (r, h / 2), (ri, h / 2)], closed=True)
    elif t == "cone":
        r, rt, h = shape["radius"], shape["top_radius"], shape["height"]
        _lathe(bm, [(0, -h / 2), (r, -h / 2)] + ([(rt, h / 2)] if rt > 0 else []) + [(0, h / 2)])
    elif t == "torus":
        R, r = shape["radius"], shape["tube_radius"]
        _lathe(bm, [(R + x, y) for x, y in _arc(r, 0, 0, 2 * math.pi, SEGMENTS)[:-1]], closed=True)
    elif t == "plane":
        # A half-space: drawn as a square through its point, as wide as the domain's diagonal twice.
        s = ctx["plane_size"] / 2
        n = Vector(shape.get("normal", (0, 1, 0))).normalized()
        turn = Vector((0, 1, 0)).rotation_difference(n).to_matrix()
        vs = [bm.verts.new(turn @ Vector(c)) for c in ((-s, 0, -s), (-s, 0, s), (s, 0, s), (s, 0, -s))]
        bm.faces.new(vs)
    elif t == "mesh":
        path = ctx["resolve"](shape["file"])
        try:
            verts, faces = mesh_files.read_mesh(path)
        except OSError as e:
            raise ShapeError(f"mesh {path}: {e.strerror}") from e
        vs = [bm.verts.new(v) for v in verts]
        for f in faces:
            try:
                bm.faces.new([vs[i] for i in f])
            except ValueError:  # a face repeated, or with a vertex twice: nothing to draw
                pass
    else:
        raise ShapeError(f"shape type {t!r} is not one wisp knows")
    bmesh.ops.recalc_face_normals(bm, faces=bm.faces)


def _temp_object(mesh, ctx):
    obj = bpy.data.objects.new("wisp-temp", mesh)
    ctx["scratch"].objects.link(obj)
    return obj


def _evaluated(obj, ctx):
    """obj's mesh with its modifiers applied, as a new mesh."""
    ctx["view_layer"].update()
    depsgraph = ctx["depsgraph"]()
    return bpy.data.meshes.new_from_object(obj.evaluated_get(depsgraph))


def _discard(objs):
    for o in objs:
        mesh = o.data
        bpy.data.objects.remove(o)
        if mesh.users == 0:
            bpy.data.meshes.remove(mesh)


def _boolean(first, others, operation, ctx):
    """`first` combined with each of `others` by the exact Boolean solver."""
    base = _temp_object(first, ctx)
    tools = [_temp_object(m, ctx) for m in others]
    for tool in tools:
        mod = base.modifiers.new("wisp", "BOOLEAN")
        mod.operation = operation
        mod.solver = "EXACT"
        mod.object = tool
        tool.hide_render = tool.hide_viewport = True
    result = _evaluated(base, ctx)
    _discard([base] + tools)
    return result


def _shell(child, shape, ctx):
    """A wall `thickness` thick inside the child's surface; with `open`, the
    side of the child's bounds facing that way cut off one thickness in."""
    t = shape["thickness"]
    obj = _temp_object(child, ctx)
    mod = obj.modifiers.new("wisp", "SOLIDIFY")
    mod.thickness = t
    mod.offset = -1.0  # inward from the outward-facing surface
    # Complex mode with constraints keeps every face exactly one thickness
    # from its offset, at edges and corners too (simple mode's even offset
    # is only near it where more than two faces meet).
    mod.solidify_mode = "NON_MANIFOLD"
    mod.nonmanifold_thickness_mode = "CONSTRAINTS"
    walled = _evaluated(obj, ctx)
    lo = Vector([min(v.co[k] for v in child.vertices) for k in range(3)])
    hi = Vector([max(v.co[k] for v in child.vertices) for k in range(3)])
    _discard([obj])
    side = shape.get("open", "")
    if not side:
        return walled
    axis = "xyz".index(side[1])
    # A box over the open side, from one thickness in to beyond the bounds.
    pad = (hi - lo).length + t
    box_lo, box_hi = lo - Vector((pad, pad, pad)), hi + Vector((pad, pad, pad))
    if side[0] == "+":
        box_lo[axis] = hi[axis] - t
    else:
        box_hi[axis] = lo[axis] + t
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=1.0)
    bmesh.ops.scale(bm, vec=box_hi - box_lo, verts=bm.verts)
    bmesh.ops.translate(bm, vec=(box_lo + box_hi) / 2, verts=bm.verts)
    cutter = bpy.data.meshes.new("wisp-cut")
    bm.to_mesh(cutter)
    bm.free()
    return _boolean(walled, [cutter], "DIFFERENCE", ctx)


def shape_mesh(shape, ctx, name="collider"):
    """A new mesh of `shape` in its parent's frame (the world, for a collider's shape).

    ctx: plane_size (m), resolve (a mesh file's path), scratch (a collection
    for temporary objects), view_layer and depsgraph (a function returning it)."""
    t = shape["type"]
    if t in ("union", "intersection", "difference", "shell"):
        children = [shape_mesh(c, ctx) for c in shape["children"]]
        if t == "shell":
            mesh = _shell(children[0], shape, ctx)
        else:
            op = {"union": "UNION", "intersection": "INTERSECT", "difference": "DIFFERENCE"}[t]
            mesh = _boolean(children[0], children[1:], op, ctx)
        # The children's meshes went with their temporary objects.
    else:
        mesh = bpy.data.meshes.new(name)
        bm = bmesh.new()
        _primitive(bm, shape, ctx)
        bm.to_mesh(mesh)
        bm.free()
    mesh.transform(placement(shape))
    mesh.name = name
    return mesh
