"""The scene's render section: wisp's camera, light, sky, background and
ground (src/render/camera.cpp, docs/scene-format.md "output.render"), in
wisp's coordinates under the run's root object."""

import math

import bpy
from mathutils import Matrix, Vector


def default_framing(lo, hi):
    """wisp's default_framing (include/wisp/camera.h): from in front (+z), a
    little above and to the right, the domain's bounding sphere filling the
    vertical field of view, 5% beyond. Returns (eye, target, fov in rad)."""
    lo, hi = Vector(lo), Vector(hi)
    fov = 0.7
    target = (lo + hi) * 0.5
    radius = 0.5 * (hi - lo).length
    dist = radius / math.tan(0.5 * fov) * 1.05
    return target + Vector((0.35, 0.3, 1.0)).normalized() * dist, target, fov


def camera_basis(eye, target):
    """wisp's look_along: image up is the world's +y projected (-z looking
    straight up or down). Returns the camera's matrix: Blender cameras look
    along their -z with +y up."""
    forward = (Vector(target) - Vector(eye)).normalized()
    right = forward.cross(Vector((0, 1, 0)))
    if right.length < 1e-6:
        right = forward.cross(Vector((0, 0, -1)))
    right.normalize()
    up = right.cross(forward)
    m = Matrix((right, up, -forward)).transposed().to_4x4()
    m.translation = Vector(eye)
    return m


def camera_framing(scene):
    """(eye, target, vertical fov in rad) of the scene's render camera."""
    cam = scene.get("output", {}).get("render", {}).get("camera")
    if cam:
        return Vector(cam["position"]), Vector(cam["target"]), math.radians(cam.get("fov", 40.0))
    domain = scene.get("domain", {})
    return default_framing(domain.get("min", (-1, 0, -1)), domain.get("max", (1, 3, 1)))


def make_camera(name, scene):
    eye, target, fov = camera_framing(scene)
    data = bpy.data.cameras.new(name)
    data.sensor_fit = "VERTICAL"
    data.angle_y = fov
    size = (Vector(scene["domain"]["max"]) - Vector(scene["domain"]["min"])).length
    data.clip_start = 0.01 * size / 3
    data.clip_end = 100 * size + (eye - target).length
    obj = bpy.data.objects.new(name, data)
    obj.matrix_basis = camera_basis(eye, target)
    return obj


def make_light(name, render):
    """wisp's light: the sun along `direction`, or a point lamp at
    `position` (wisp's falls off as 1/r^2 from 1 m: its radiance at 1 m is
    that of the sun of the same intensity, a power of 4 pi intensity)."""
    light = render.get("light", {})
    colour = light.get("color", (1, 0.96, 0.9))
    intensity = light.get("intensity", 3.0)
    if light.get("type", "directional") == "point":
        data = bpy.data.lights.new(name, "POINT")
        data.energy = 4 * math.pi * intensity
        obj = bpy.data.objects.new(name, data)
        obj.location = Vector(light.get("position", (0, 3, 0)))
    else:
        data = bpy.data.lights.new(name, "SUN")
        data.energy = intensity
        obj = bpy.data.objects.new(name, data)
        direction = Vector(light.get("direction", (-0.5, -1, -0.35))).normalized()
        obj.rotation_mode = "QUATERNION"
        obj.rotation_quaternion = direction.to_track_quat("-Z", "Y")  # a sun shines along its -z
    data.color = colour
    return obj


def set_world(scene_bl, render):
    """The sky lights the scene from every side; the camera sees the
    background colour behind everything, as in wisp's renders."""
    sky = render.get("sky", {})
    sky_colour = [c * sky.get("intensity", 0.35) for c in sky.get("color", (0.55, 0.65, 0.8))]
    background = render.get("background", (0.62, 0.68, 0.76))
    world = bpy.data.worlds.new("wisp sky")
    world.use_nodes = True
    nodes, links = world.node_tree.nodes, world.node_tree.links
    for n in list(nodes):
        nodes.remove(n)
    out = nodes.new("ShaderNodeOutputWorld")
    lit = nodes.new("ShaderNodeBackground")
    lit.inputs["Color"].default_value = (*sky_colour, 1.0)
    seen = nodes.new("ShaderNodeBackground")
    seen.inputs["Color"].default_value = (*background, 1.0)
    path = nodes.new("ShaderNodeLightPath")
    mix = nodes.new("ShaderNodeMixShader")
    links.new(path.outputs["Is Camera Ray"], mix.inputs["Fac"])
    links.new(lit.outputs["Background"], mix.inputs[1])
    links.new(seen.outputs["Background"], mix.inputs[2])
    links.new(mix.outputs["Shader"], out.inputs["Surface"])
    world.color = background
    scene_bl.world = world


def ground_mesh(name, scene):
    """wisp's ground: a plane at the domain's floor (its min y, whatever
    gravity is), ten domain diagonals wide."""
    lo, hi = Vector(scene["domain"]["min"]), Vector(scene["domain"]["max"])
    s = 5 * (hi - lo).length
    c = (lo + hi) * 0.5
    y = lo.y
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([(c.x - s, y, c.z - s), (c.x - s, y, c.z + s), (c.x + s, y, c.z + s), (c.x + s, y, c.z - s)],
                     [], [(0, 1, 2, 3)])
    return mesh
