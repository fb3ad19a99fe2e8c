"""wisp's axes to Blender's. wisp has no fixed up axis: up is against the
scene's gravity (-y by default, so y is up). Blender's up is +z. One rotation,
on the run's root object, turns wisp's up onto +z; everything under the root
keeps wisp's coordinates in metres, so the volumes, colliders, camera and
particles need no conversion of their own."""

from mathutils import Quaternion, Vector


def up_axis(gravity):
    """The unit world axis against gravity's largest component; +y (wisp's
    default) when there is no gravity."""
    g = Vector(gravity)
    if g.length == 0:
        return Vector((0, 1, 0))
    i = max(range(3), key=lambda k: abs(g[k]))
    up = Vector((0, 0, 0))
    up[i] = -1.0 if g[i] > 0 else 1.0
    return up


def wisp_to_blender(gravity):
    """The rotation that takes wisp's up axis to Blender's +z. For y up it is
    +90 degrees about x: wisp (x, y, z) lands at Blender (x, -z, y)."""
    up = up_axis(gravity)
    if up.z < -0.5:  # upside down: half a turn about x keeps x where it is
        return Quaternion((1, 0, 0), 3.141592653589793)
    return up.rotation_difference(Vector((0, 0, 1)))
