"""File > Import > wisp run: a finished wisp run folder as Blender objects
(docs/blender.md)."""

bl_info = {
    "name": "wisp run importer",
    "description": "Imports a wisp smoke run: its VDB volumes or particles, colliders, domain, camera and timeline",
    "author": "wisp",
    "version": (1, 0, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > wisp run",
    "category": "Import-Export",
}

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty

from . import importer, points
from .run_folder import RunError


class WISP_OT_import_run(bpy.types.Operator):
    """Import a wisp run folder: smoke, colliders, domain, camera and frame range"""

    bl_idname = "import_scene.wisp_run"
    bl_label = "Import wisp run"
    bl_options = {"REGISTER", "UNDO"}

    directory: StringProperty(name="Run folder", subtype="DIR_PATH",
                              description="The folder `wisp run` wrote (it holds scene.resolved.json)")
    filter_folder: BoolProperty(default=True, options={"HIDDEN"})
    source: EnumProperty(
        name="Smoke",
        items=[("AUTO", "Automatic", "The VDB volumes when the run has vdb/, else the particles"),
               ("VOLUME", "Volume", "vdb/frame_NNNNN.vdb as a volume sequence (wisp export DIR --format vdb)"),
               ("POINTS", "Particles", "frames/frame_NNNNN.ply as a point cloud, one frame at a time")],
        default="AUTO")
    emission_scale: FloatProperty(
        name="Glow", default=1.0, min=0.0, soft_max=1e4,
        description="Multiplies the smoke's blackbody emission (1 = physical: smoke below about 800 K does not glow)")

    def invoke(self, context, event):
        context.window_manager.fileselect_add(self)
        return {"RUNNING_MODAL"}

    def execute(self, context):
        try:
            root, warnings = importer.import_run(context, self.directory, self.source, self.emission_scale)
        except (RunError, ValueError, OSError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        for w in warnings:
            self.report({"WARNING"}, w)
        self.report({"INFO"}, f"imported {root.name}")
        return {"FINISHED"}


def menu_import(self, context):
    self.layout.operator(WISP_OT_import_run.bl_idname, text="wisp run")


def register():
    bpy.utils.register_class(WISP_OT_import_run)
    bpy.types.TOPBAR_MT_file_import.append(menu_import)
    points.register()


def unregister():
    points.unregister()
    bpy.types.TOPBAR_MT_file_import.remove(menu_import)
    bpy.utils.unregister_class(WISP_OT_import_run)
