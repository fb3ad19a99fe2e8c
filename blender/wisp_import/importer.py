"""A wisp run folder as Blender objects, in a new collection named after the
scene, all under one root empty whose rotation turns wisp's up axis to
Blender's +z (axes.py):

  <name>            the root: an empty, the axis rotation
    domain          an empty drawn as a cube, the simulated box
    smoke           the vdb/ sequence as a Volume object (or, without it or when
                    asked, `particles`: the frame files as a point cloud)
    collider N      one mesh per collider, coloured by its material, keyed
                    at every frame where it moves
    camera          the render camera (the scene's output.render.camera, or
                    wisp's default framing), made the scene's camera
    light, ground   wisp's render light and floor
and the scene's frame rate, frame range and render size."""

import bpy
from mathutils import Vector

from . import axes, framing, materials, motion, points, shapes
from .run_folder import Run


def _link(obj, collection, root):
    collection.objects.link(obj)
    if root is not None:
        obj.parent = root
    return obj


def _set_timeline(scene_bl, scene):
    out = scene.get("output", {})
    fps = float(out.get("fps", 30))
    # Blender's rate is fps / fps_base with a whole fps: 29.97 is 30 / 1.001.
    scene_bl.render.fps = max(1, round(fps))
    scene_bl.render.fps_base = scene_bl.render.fps / fps
    scene_bl.frame_start = 0
    scene_bl.frame_end = int(out.get("frames", 150))
    w, h = out.get("render", {}).get("size", (640, 480))
    scene_bl.render.resolution_x, scene_bl.render.resolution_y = int(w), int(h)
    scene_bl.render.resolution_percentage = 100
    _denoise_only_if_built(scene_bl)


def _denoise_only_if_built(scene_bl):
    """Cycles denoises final renders by default, and a Blender built without
    OpenImageDenoise (Debian's) then refuses to render at all."""
    try:
        import _cycles
    except ImportError:
        return
    if not getattr(_cycles, "with_openimagedenoise", True):
        scene_bl.cycles.use_denoising = False


def _smoke_volume(run, collection, root, emission_scale):
    frames = sorted(run.volumes)
    vol = bpy.data.volumes.new("smoke")
    vol.filepath = run.volumes[frames[0]]
    if len(frames) > 1:
        vol.is_sequence = True
        # Scene frame f reads vdb/frame_f.vdb: Blender counts the sequence
        # from 1 at frame_start, and the offset takes it back to wisp's 0.
        vol.frame_start = 0
        vol.frame_offset = -1
        vol.frame_duration = frames[-1] + 1
        vol.sequence_mode = "CLIP"
    ext, albedo, colour = materials.smoke_optics(run.scene, run.stats())
    vol.materials.append(materials.smoke_material("wisp smoke", ext, albedo, colour, emission_scale))
    return _link(bpy.data.objects.new("smoke", vol), collection, root)


def _particles(run, collection, root, frame):
    mesh = bpy.data.meshes.new("particles")
    obj = _link(bpy.data.objects.new("particles", mesh), collection, root)
    obj[points.RUN_KEY] = run.path
    obj["wisp_colours"] = [float(v) for v in points.composition_colours(run.scene).ravel()]
    spacing = run.scene["solver"]["particle_spacing"]
    points.points_modifier(obj, 0.5 * spacing, materials.points_material("wisp particles"))
    points.load_frame(obj, frame)
    return obj


def _colliders(run, collection, root, context, warnings):
    domain = run.scene["domain"]
    scratch = bpy.data.collections.new("wisp scratch")
    context.scene.collection.children.link(scratch)
    ctx = {
        "plane_size": 2 * (Vector(domain["max"]) - Vector(domain["min"])).length,
        "resolve": run.resolve,
        "scratch": scratch,
        "view_layer": context.view_layer,
        "depsgraph": context.evaluated_depsgraph_get,
    }
    made = []
    try:
        for i, col in enumerate(run.scene.get("colliders", [])):
            name = f"collider {i} ({col['shape']['type']})"
            try:
                mesh = shapes.shape_mesh(col["shape"], ctx, name)
            except (shapes.ShapeError, OSError, ValueError) as e:
                warnings.append(f"{name}: {e}")
                continue
            container = col.get("role") == "container"
            mesh.materials.append(materials.collider_material(col.get("material", "default"), container))
            obj = _link(bpy.data.objects.new(name, mesh), collection, root)
            obj["wisp_material"] = col.get("material", "default")
            obj["wisp_role"] = col.get("role", "obstacle")
            out = run.scene.get("output", {})
            motion.animate(obj, col, float(out.get("fps", 30)), int(out.get("frames", 150)))
            made.append(obj)
    finally:
        bpy.data.collections.remove(scratch)
    return made


def import_run(context, path, source="AUTO", emission_scale=1.0):
    """Imports the run in `path`; returns (root object, warnings)."""
    run = Run(path)
    scene = run.scene
    warnings = []
    if source == "AUTO":
        source = "VOLUME" if run.volumes else "POINTS"
    if source == "VOLUME" and not run.volumes:
        raise ValueError(f"{run.path}: no vdb/ volumes; run `wisp export {run.path} --format vdb` first")
    if source == "POINTS" and not run.frames:
        raise ValueError(f"{run.path}: no frames/frame_NNNNN.ply")

    collection = bpy.data.collections.new(run.name)
    context.scene.collection.children.link(collection)
    root = _link(bpy.data.objects.new(run.name, None), collection, None)
    root.empty_display_type = "ARROWS"
    root.rotation_mode = "QUATERNION"
    root.rotation_quaternion = axes.wisp_to_blender(scene.get("ambient", {}).get("gravity", (0, -9.81, 0)))
    root["wisp_run"] = run.path

    lo, hi = Vector(scene["domain"]["min"]), Vector(scene["domain"]["max"])
    domain = _link(bpy.data.objects.new("domain", None), collection, root)
    domain.empty_display_type = "CUBE"  # a cube from -1 to 1, scaled to the half extents
    domain.location = (lo + hi) / 2
    domain.scale = (hi - lo) / 2

    _set_timeline(context.scene, scene)
    first = min(run.volumes if source == "VOLUME" else run.frames)
    if source == "VOLUME":
        _smoke_volume(run, collection, root, emission_scale)
    else:
        _particles(run, collection, root, context.scene.frame_current)
    _colliders(run, collection, root, context, warnings)

    render = scene.get("output", {}).get("render", {})
    camera = _link(framing.make_camera("camera", scene), collection, root)
    context.scene.camera = camera
    _link(framing.make_light("light", render), collection, root)
    framing.set_world(context.scene, render)
    if render.get("ground", True):
        ground_mesh = framing.ground_mesh("ground", scene)
        ground_mesh.materials.append(materials.ground_material(render.get("ground_color", (0.42, 0.4, 0.37))))
        _link(bpy.data.objects.new("ground", ground_mesh), collection, root)

    if context.scene.frame_current < context.scene.frame_start or context.scene.frame_current > context.scene.frame_end:
        context.scene.frame_set(first)
    return root, warnings
