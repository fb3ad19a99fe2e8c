"""The packaged add-on: installed from its zip into an empty user scripts
folder (BLENDER_USER_SCRIPTS) and enabled, it registers File > Import >
wisp run from that folder, not from the source tree.

blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_package.py -- ZIP SCRIPTS_DIR"""

import os
import sys

import addon_utils
import bpy

zip_path, scripts = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.preferences.addon_install(filepath=zip_path)
installed = os.path.join(scripts, "addons", "wisp_import", "__init__.py")
assert os.path.isfile(installed), f"the zip did not install {installed}"
module = addon_utils.enable("wisp_import", default_set=True)
assert module is not None, "the add-on did not enable"
assert os.path.realpath(module.__file__) == os.path.realpath(installed), f"enabled {module.__file__}, not the installed copy"
assert hasattr(bpy.types, "IMPORT_SCENE_OT_wisp_run"), "the import operator is not registered"
menu = [f.__name__ for f in bpy.types.TOPBAR_MT_file_import._dyn_ui_initialize()]
assert "menu_import" in menu, f"File > Import has no wisp run entry: {menu}"
print("the packaged add-on installs and enables")
