"""Collider motion (docs/scene-format.md, "Collider motion") as keyframes on
the collider's object, one per frame, with the pose wisp gives it at that
frame's time (src/colliders/motion.cpp): world = pivot + translation(t) +
rotation(t) (rest - pivot), the mesh being the rest pose."""

import math

import bpy
from mathutils import Matrix, Quaternion, Vector

from .shapes import rotation


def pose(motion, t):
    """(rotation, translation) of a motion at time t (s)."""
    keys = motion.get("keyframes")
    if not keys:
        w = Vector(motion.get("angular_velocity", (0, 0, 0)))
        turn = Quaternion(w.normalized(), math.fmod(w.length * t, 2 * math.pi)) if w.length > 0 else Quaternion()
        return turn, Vector(motion.get("velocity", (0, 0, 0))) * t

    def key(k):
        return rotation(k.get("rotation")), Vector(k.get("position", (0, 0, 0)))
    if t <= keys[0]["time"]:
        return key(keys[0])
    if t >= keys[-1]["time"]:
        return key(keys[-1])
    i = next(i for i, k in enumerate(keys) if k["time"] > t)
    (qa, pa), (qb, pb) = key(keys[i - 1]), key(keys[i])
    u = (t - keys[i - 1]["time"]) / (keys[i]["time"] - keys[i - 1]["time"])
    if motion.get("interpolation") == "smooth":
        u = u * u * (3 - 2 * u)
    return qa.slerp(qb, u), pa.lerp(pb, u)


def is_moving(motion):
    return bool(motion) and (bool(motion.get("keyframes")) or Vector(motion.get("velocity", (0, 0, 0))).length > 0
                             or Vector(motion.get("angular_velocity", (0, 0, 0))).length > 0)


def animate(obj, collider, fps, frames):
    """Keys obj's location and rotation at frames 0..frames."""
    motion = collider.get("motion") or {}
    if not is_moving(motion):
        return
    shape = collider["shape"]
    pivot = Vector(motion.get("pivot", shape.get("point" if shape["type"] == "plane" else "center", (0, 0, 0))))
    obj.rotation_mode = "QUATERNION"
    channels = [("location", 3), ("rotation_quaternion", 4)]
    values = {name: [[] for _ in range(n)] for name, n in channels}
    for f in range(frames + 1):
        q, tr = pose(motion, f / fps)
        m = Matrix.Translation(pivot + tr) @ q.to_matrix().to_4x4() @ Matrix.Translation(-pivot)
        loc, rot, _ = m.decompose()
        for c in range(3):
            values["location"][c] += [f, loc[c]]
        for c in range(4):
            values["rotation_quaternion"][c] += [f, rot[c]]
    obj.animation_data_create()
    action = obj.animation_data.action = bpy.data.actions.new(f"{obj.name} motion")
    for name, n in channels:
        for c in range(n):
            fc = action.fcurves.new(name, index=c)
            fc.keyframe_points.add(frames + 1)
            fc.keyframe_points.foreach_set("co", values[name][c])
            for k in fc.keyframe_points:
                k.interpolation = "LINEAR"
            fc.update()
