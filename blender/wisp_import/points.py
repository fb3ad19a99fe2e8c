"""The particles as a point cloud: one mesh of vertices, replaced from
frames/frame_NNNNN.ply whenever the frame changes, with every property of
the frame file as a point attribute of the same name, `velocity` (vx, vy,
vz) as a vector and `color`, the aerosol's colour of each particle's
composition. A Geometry Nodes modifier turns the vertices into points of
half a particle spacing, so that Cycles renders them, coloured by
`point_color` (the `color` of the vertices, stored on the points)."""

import os

import bpy
import numpy as np
from bpy.app.handlers import persistent

from . import ply

RUN_KEY = "wisp_run"  # custom property of a particle object: its run folder


def frame_path(run_dir, frame):
    return os.path.join(run_dir, "frames", f"frame_{frame:05d}.ply")


def _attribute(mesh, name, kind, values):
    attr = mesh.attributes.get(name) or mesh.attributes.new(name, kind, "POINT")
    field = {"FLOAT_VECTOR": "vector", "FLOAT_COLOR": "color"}.get(kind, "value")
    attr.data.foreach_set(field, np.ascontiguousarray(values).ravel())


def fill(mesh, rows, colours):
    """Replaces the mesh's vertices with the frame's particles."""
    mesh.clear_geometry()
    n = len(rows)
    mesh.vertices.add(n)
    if n:
        mesh.vertices.foreach_set("co", ply.positions(rows).ravel())
    for name in rows.dtype.names:
        if name in ("x", "y", "z"):
            continue
        kind = "FLOAT" if rows.dtype[name].kind == "f" else "INT"
        _attribute(mesh, name, kind, rows[name].astype(np.float32 if kind == "FLOAT" else np.int32))
    if {"vx", "vy", "vz"} <= set(rows.dtype.names):
        _attribute(mesh, "velocity", "FLOAT_VECTOR", np.stack([rows["vx"], rows["vy"], rows["vz"]], axis=1))
    if "composition" in rows.dtype.names and len(colours):
        index = np.minimum(rows["composition"].astype(np.int64), len(colours) - 1)
        rgba = np.concatenate([colours[index], np.ones((n, 1), np.float32)], axis=1)
        _attribute(mesh, "color", "FLOAT_COLOR", rgba.astype(np.float32))
    mesh.update()


def composition_colours(scene):
    """(number of compositions, 3) colours, in file order, as the frame
    files number them."""
    comps = list(scene.get("compositions", {}).values())
    return np.array([c.get("color", (0.8, 0.8, 0.8)) for c in comps], np.float32).reshape(-1, 3)


def load_frame(obj, frame):
    """Shows frame `frame` of obj's run (no points where there is no file)."""
    path = frame_path(obj[RUN_KEY], frame)
    rows = ply.read_ply(path) if os.path.isfile(path) else np.zeros(0, [("x", "<f4"), ("y", "<f4"), ("z", "<f4")])
    fill(obj.data, rows, np.array(obj.get("wisp_colours", []), np.float32).reshape(-1, 3))
    obj["wisp_frame"] = frame


def _new_socket(group, name, socket_type, in_out):
    if hasattr(group, "interface"):  # Blender 4
        group.interface.new_socket(name, in_out=in_out, socket_type=socket_type)
    else:
        (group.inputs if in_out == "INPUT" else group.outputs).new(socket_type, name)


def points_modifier(obj, radius, material):
    """Vertices to render points of `radius` (m), with `material`."""
    group = bpy.data.node_groups.new("wisp particles", "GeometryNodeTree")
    _new_socket(group, "Geometry", "NodeSocketGeometry", "INPUT")
    _new_socket(group, "Geometry", "NodeSocketGeometry", "OUTPUT")
    nodes, links = group.nodes, group.links
    gin = nodes.new("NodeGroupInput")
    gout = nodes.new("NodeGroupOutput")
    to_points = nodes.new("GeometryNodeMeshToPoints")
    to_points.inputs["Radius"].default_value = radius
    set_mat = nodes.new("GeometryNodeSetMaterial")
    set_mat.inputs["Material"].default_value = material
    links.new(gin.outputs[0], to_points.inputs["Mesh"])
    # Blender 3.4's Cycles does not see the attributes Mesh to Points carries
    # over from the vertices (the shader reads 0), nor one stored again under
    # the same name; one stored under a new name it sees: `point_color`.
    read = nodes.new("GeometryNodeInputNamedAttribute")
    read.data_type = "FLOAT_COLOR"
    read.inputs["Name"].default_value = "color"
    store = nodes.new("GeometryNodeStoreNamedAttribute")
    store.data_type = "FLOAT_COLOR"
    store.domain = "POINT"
    store.inputs["Name"].default_value = "point_color"
    links.new(to_points.outputs["Points"], store.inputs["Geometry"])
    links.new(next(o for o in read.outputs if o.type == "RGBA"), next(i for i in store.inputs if i.name == "Value" and i.type == "RGBA"))
    links.new(store.outputs["Geometry"], set_mat.inputs["Geometry"])
    links.new(set_mat.outputs["Geometry"], gout.inputs[0])
    mod = obj.modifiers.new("wisp particles", "NODES")
    mod.node_group = group


@persistent
def on_frame_change(scene, depsgraph=None):
    for obj in scene.objects:
        if RUN_KEY in obj and obj.type == "MESH" and obj.get("wisp_frame") != scene.frame_current:
            load_frame(obj, scene.frame_current)


def register():
    if on_frame_change not in bpy.app.handlers.frame_change_pre:
        bpy.app.handlers.frame_change_pre.append(on_frame_change)


def unregister():
    if on_frame_change in bpy.app.handlers.frame_change_pre:
        bpy.app.handlers.frame_change_pre.remove(on_frame_change)
