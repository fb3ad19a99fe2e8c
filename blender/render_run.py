"""Renders one frame of a wisp run with Cycles from the command line, with
the add-on from this folder (it need not be installed):

blender -b --factory-startup --python blender/render_run.py -- RUN_DIR FRAME OUT.png [PERCENT [SAMPLES]]

PERCENT scales the scene's output.render.size (default 100); SAMPLES are
Cycles' samples per pixel (default 64)."""

import os
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(args) < 3:
    raise SystemExit(__doc__)
run_dir, frame, out = args[0], int(args[1]), os.path.abspath(args[2])
percent = int(args[3]) if len(args) > 3 else 100
samples = int(args[4]) if len(args) > 4 else 64

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wisp_import  # noqa: E402

for obj in list(bpy.data.objects):  # the startup file's cube, camera and lamp
    bpy.data.objects.remove(obj)
wisp_import.register()
if bpy.ops.import_scene.wisp_run(directory=run_dir) != {"FINISHED"}:
    raise SystemExit(f"could not import {run_dir}")
scene = bpy.context.scene
scene.frame_set(frame)
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.render.resolution_percentage = percent
scene.view_settings.view_transform = "Standard"  # wisp's renders use no filmic curve
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
