"""The Blender add-on, headless: enables it from the source tree, imports the
run tests/blender/make_run.cmake made, and checks what it made.

blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_import.py -- CASE RUN_DIR SOURCE_DIR

CASE volume: the volume sequence, colliders, domain, camera and timeline are
where wisp has them (wisp's y up is Blender's z up: wisp (x, y, z) is
Blender (x, -z, y)), and a Cycles render shows the smoke where the camera
sees the particles' centroid, against a render with the volume hidden; the
same comparison with the volume moved away must find nothing there.
CASE points: the point cloud has as many points as each frame file has
rows, with the files' values, and follows the timeline."""

import json
import math
import os
import struct
import sys
import tempfile

import bpy
import bmesh
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

case, run_dir, source_dir = sys.argv[sys.argv.index("--") + 1:][:3]
sys.path.insert(0, os.path.join(source_dir, "blender"))
import wisp_import  # noqa: E402  (from the tree, not an installed copy)

FRAME = 2  # the frame the volume test renders
failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def to_blender(p):
    """wisp (x, y, z), y up, to Blender (x, -z, y), z up."""
    return Vector((p[0], -p[2], p[1]))


def stats(frame):
    with open(os.path.join(run_dir, "stats.jsonl")) as f:
        return [json.loads(line) for line in f][frame]


def ply_rows(frame):
    """The row count and the first row's temperature of a frame file, read here
    without the add-on's reader."""
    with open(os.path.join(run_dir, "frames", f"frame_{frame:05d}.ply"), "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    count = int(next(line for line in header if line.startswith("element vertex")).split()[2])
    sizes = {"float": 4, "uint": 4, "uchar": 1}
    props = [line.split()[1:] for line in header if line.startswith("property")]
    offset = 0
    for kind, name in props:
        if name == "temperature":
            break
        offset += sizes[kind]
    first_t = struct.unpack_from("<f", data, end + offset)[0] if count else None
    return count, first_t


def clear_startup_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)


def mesh_volume_and_centre(obj):
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    bm.transform(obj.matrix_world)
    volume = bm.calc_volume(signed=False)
    centre = sum((v.co for v in bm.verts), Vector()) / len(bm.verts)
    bm.free()
    return volume, centre


def render(scene, path):
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    img = bpy.data.images.load(path)
    w, h = img.size
    px = list(img.pixels)
    bpy.data.images.remove(img)
    return w, h, px


def patch_difference(a, b, w, h, cx, cy, r=1):
    """Mean absolute RGB difference of two images over the (2r+1)^2 pixels around (cx, cy)."""
    total, n = 0.0, 0
    for y in range(max(0, cy - r), min(h, cy + r + 1)):
        for x in range(max(0, cx - r), min(w, cx + r + 1)):
            i = 4 * (y * w + x)
            total += sum(abs(a[i + c] - b[i + c]) for c in range(3))
            n += 3
    return total / max(n, 1)


def test_volume():
    scene = bpy.context.scene
    resolved = json.load(open(os.path.join(run_dir, "scene.resolved.json")))
    check(bpy.ops.import_scene.wisp_run(directory=run_dir, source="VOLUME") == {"FINISHED"}, "the import finishes")
    check(scene.frame_start == 0 and scene.frame_end == resolved["output"]["frames"], "frame range 0..output.frames")
    check(abs(scene.render.fps / scene.render.fps_base - resolved["output"]["fps"]) < 1e-6, "frame rate output.fps")
    check((scene.render.resolution_x, scene.render.resolution_y) == tuple(resolved["output"]["render"]["size"]),
          "render size output.render.size")

    smoke = bpy.data.objects["smoke"]
    scene.frame_set(FRAME)
    smoke.data.grids.load()
    check(os.path.basename(smoke.data.grids.frame_filepath) == f"frame_{FRAME:05d}.vdb",
          f"frame {FRAME} shows vdb/frame_{FRAME:05d}.vdb (got {smoke.data.grids.frame_filepath!r})")
    check({"density", "temperature"} <= {g.name for g in smoke.data.grids}, "the volume has the density and temperature grids")

    # The particles' centroid lies inside the volume's bounds, in Blender's axes.
    centroid = to_blender(stats(FRAME)["centroid"])
    ev = smoke.evaluated_get(bpy.context.evaluated_depsgraph_get())
    corners = [ev.matrix_world @ Vector(c) for c in ev.bound_box]
    lo = Vector([min(c[k] for c in corners) for k in range(3)])
    hi = Vector([max(c[k] for c in corners) for k in range(3)])
    check(all(lo[k] < centroid[k] < hi[k] for k in range(3)), f"the centroid {tuple(centroid)} is inside the volume's bounds {tuple(lo)}..{tuple(hi)}")

    # The domain, a cube empty from min to max.
    dom = bpy.data.objects["domain"]
    dlo, dhi = Vector(resolved["domain"]["min"]), Vector(resolved["domain"]["max"])
    check((dom.matrix_world.translation - to_blender((dlo + dhi) / 2)).length < 1e-5, "the domain's centre")
    # The root turns the cube; its scale along each of its own axes is wisp's half extent there.
    check(dom.empty_display_type == "CUBE" and (Vector(dom.matrix_world.to_scale()) - (dhi - dlo) / 2).length < 1e-5,
          "the domain's half extents")

    # Colliders: same size (their volume) and placement (their centre) as in the scene.
    colliders = sorted((o for o in bpy.data.objects if o.name.startswith("collider")), key=lambda o: o.name)
    check(len(colliders) == len(resolved["colliders"]), "one mesh per collider")
    tube = math.pi * (0.08 ** 2 - 0.06 ** 2) * 0.3
    cup = math.pi * (0.06 ** 2 * 0.09 - 0.05 ** 2 * 0.08)  # a shell of a cylinder, open at the top
    polygon = 48 / (2 * math.pi) * math.sin(2 * math.pi / 48)  # a 48-gon's area over its circle's
    expected = [(0.5 * 0.03 * 0.5, (0, 0.85, 0)), (tube * polygon, (-0.3, 0.2, 0.1)), (cup * polygon, None)]
    for obj, (vol, centre) in zip(colliders, expected):
        got_vol, got_centre = mesh_volume_and_centre(obj)
        check(abs(got_vol - vol) < 0.01 * vol, f"{obj.name}: volume {got_vol:.6g} m^3, expected {vol:.6g}")
        if centre is not None:
            check((got_centre - to_blender(centre)).length < 1e-3, f"{obj.name}: centre {tuple(got_centre)}")
    check(colliders[2].active_material.name.startswith("wisp glass"), "the glass cup has the glass material")
    # The keyframed box: at rest at frame 0, at its last key (0.1 m up, a quarter turn about y) from frame 3.
    box = colliders[3]
    for frame, centre in ((0, (-0.3, 0.6, -0.3)), (3, (-0.3, 0.7, -0.3))):
        scene.frame_set(frame)
        _, got_centre = mesh_volume_and_centre(box)
        check((got_centre - to_blender(centre)).length < 1e-4, f"the moving box at frame {frame}: centre {tuple(got_centre)}")
    corner = box.matrix_world @ Vector(max(box.data.vertices, key=lambda v: sum(v.co)).co)  # wisp (+, +, +) at rest
    check((corner - to_blender((-0.3 + 0.05, 0.7 + 0.025, -0.3 - 0.05))).length < 1e-4,
          f"the moving box is turned a quarter about y at frame 3 (its corner at {tuple(corner)})")
    scene.frame_set(FRAME)

    # The camera: where the scene puts it, looking at its target.
    cam = bpy.data.objects["camera"]
    rc = resolved["output"]["render"]["camera"]
    check((cam.matrix_world.translation - to_blender(rc["position"])).length < 1e-5, "the camera's position")
    u, v, _ = world_to_camera_view(scene, cam, to_blender(rc["target"]))
    check(abs(u - 0.5) < 1e-4 and abs(v - 0.5) < 1e-4, f"the camera looks at its target ({u:.4f}, {v:.4f})")
    check(abs(math.degrees(cam.data.angle_y) - rc["fov"]) < 1e-3, "the camera's vertical field of view")

    # Render: the smoke changes the pixels where the camera sees the centroid.
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False
    scene.view_settings.view_transform = "Standard"
    scene.render.image_settings.file_format = "PNG"
    u, v, depth = world_to_camera_view(scene, cam, centroid)
    w, h = scene.render.resolution_x, scene.render.resolution_y
    cx, cy = int(u * w), int(v * h)  # Blender's pixels count up from the bottom row, as v does
    check(0 < cx < w - 1 and 0 < cy < h - 1 and depth > 0, f"the centroid is in view, at pixel ({cx}, {cy})")
    out = tempfile.mkdtemp(prefix="wisp-blender-")
    w, h, with_smoke = render(scene, os.path.join(out, "smoke.png"))
    smoke.hide_render = True
    _, _, without = render(scene, os.path.join(out, "no-smoke.png"))
    smoke.hide_render = False
    seen = patch_difference(with_smoke, without, w, h, cx, cy)
    check(seen > 0.05, f"the smoke changes the pixels at the centroid by {seen:.3f} (> 0.05)")
    # The same check against smoke moved 3 m aside must fail: it tests where the smoke is.
    smoke.location.x += 3.0
    _, _, moved = render(scene, os.path.join(out, "moved.png"))
    smoke.location.x -= 3.0
    aside = patch_difference(moved, without, w, h, cx, cy)
    check(aside < 0.02, f"smoke moved away changes them by {aside:.3f} (< 0.02)")


def test_points():
    scene = bpy.context.scene
    check(bpy.ops.import_scene.wisp_run(directory=run_dir, source="POINTS") == {"FINISHED"}, "the import finishes")
    obj = bpy.data.objects["particles"]
    counts = set()
    for frame in (0, 3, 1):
        scene.frame_set(frame)
        count, first_t = ply_rows(frame)
        counts.add(count)
        check(len(obj.data.vertices) == count, f"frame {frame}: {len(obj.data.vertices)} points, the file has {count}")
        t = obj.data.attributes["temperature"].data[0].value
        check(abs(t - first_t) < 1e-3, f"frame {frame}: the first point's temperature {t} is the file's {first_t}")
        check(obj.data.attributes["id"].data_type == "INT", "id is an integer attribute")
    check(len(counts) > 1, "the frames have different particle counts (the test follows the timeline)")
    # The first particle of frame 1 is where its file puts it, in Blender's axes.
    with open(os.path.join(run_dir, "frames", "frame_00001.ply"), "rb") as f:
        data = f.read()
    p = struct.unpack_from("<3f", data, data.index(b"end_header\n") + len(b"end_header\n"))
    got = obj.matrix_world @ obj.data.vertices[0].co
    check((got - to_blender(p)).length < 1e-5, f"the first point is at {tuple(got)}")
    # What renders: the modifier's point cloud, one point per particle.
    clouds = [i.object.data for i in bpy.context.evaluated_depsgraph_get().object_instances
              if i.object.name == "particles" and isinstance(i.object.data, bpy.types.PointCloud)]
    check(len(clouds) == 1 and len(clouds[0].points) == len(obj.data.vertices),
          f"the modifier makes a point cloud of {len(obj.data.vertices)} points")
    colour = tuple(clouds[0].attributes["point_color"].data[0].color)[:3] if clouds else None
    want = tuple(json.load(open(os.path.join(run_dir, "scene.resolved.json")))["compositions"]["smoke"]["color"])
    check(colour is not None and max(abs(a - b) for a, b in zip(colour, want)) < 1e-6,
          f"the points carry their composition's colour for the shader ({colour}, {want})")


def test_axes():
    """Whatever gravity's direction, the axis against it lands on Blender's +z, without a mirror."""
    from wisp_import import axes
    for g, up in (((0, -9.81, 0), (0, 1, 0)), ((0, 9.81, 0), (0, -1, 0)), ((0, 0, -9.81), (0, 0, 1)),
                  ((0, 0, 9.81), (0, 0, -1)), ((-9.81, 0, 0), (1, 0, 0)), ((9.81, 0, 0), (-1, 0, 0)),
                  ((0.3, -9.8, 0.2), (0, 1, 0)), ((0, 0, 0), (0, 1, 0))):
        q = axes.wisp_to_blender(g)
        check((q @ Vector(up) - Vector((0, 0, 1))).length < 1e-6, f"gravity {g}: wisp's up {up} is Blender's +z")
        check(abs(q.to_matrix().determinant() - 1) < 1e-6, f"gravity {g}: a rotation, no mirror")


clear_startup_scene()
wisp_import.register()
{"volume": test_volume, "points": lambda: (test_points(), test_axes())}[case]()
if failures:
    raise SystemExit(f"{len(failures)} check(s) failed: " + "; ".join(failures))
print("all checks passed")
