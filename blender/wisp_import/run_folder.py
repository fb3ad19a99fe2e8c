"""What a finished wisp run folder holds, read without Blender: the resolved
scene, the frame files, the VDB volumes and the per-frame statistics."""

import json
import os
import re

_FRAME = re.compile(r"^frame_(\d{5,})\.(ply|vdb)$")


class RunError(ValueError):
    pass


def _numbered(folder, ext):
    """{frame number: path} of folder/frame_NNNNN.<ext>."""
    out = {}
    if os.path.isdir(folder):
        for name in os.listdir(folder):
            m = _FRAME.match(name)
            if m and m.group(2) == ext:
                out[int(m.group(1))] = os.path.join(folder, name)
    return out


class Run:
    def __init__(self, path):
        self.path = os.path.abspath(path)
        scene_file = os.path.join(self.path, "scene.resolved.json")
        if not os.path.isfile(scene_file):
            raise RunError(f"{self.path}: no scene.resolved.json; choose the folder `wisp run` wrote")
        with open(scene_file, encoding="utf-8") as f:
            self.scene = json.load(f)
        self.frames = _numbered(os.path.join(self.path, "frames"), "ply")
        self.volumes = _numbered(os.path.join(self.path, "vdb"), "vdb")

    @property
    def name(self):
        return self.scene.get("name", os.path.basename(self.path))

    def stats(self):
        """The lines of stats.jsonl, in order (empty when there is none)."""
        path = os.path.join(self.path, "stats.jsonl")
        if not os.path.isfile(path):
            return []
        with open(path, encoding="utf-8") as f:
            return [json.loads(line) for line in f if line.strip()]

    def resolve(self, file):
        """A path from the scene (a mesh collider's file): absolute in a
        resolved scene; a relative one is taken from the run folder."""
        return file if os.path.isabs(file) else os.path.join(self.path, file)
