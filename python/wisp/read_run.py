"""wisp.read_run: what ``wisp run`` (or wisp.run) left in its folder, as
NumPy arrays and Python values."""

import json
import os
from collections.abc import Mapping, Sequence

from . import _wisp
from .scene import Scene

__all__ = ["read_run", "Run", "Frames", "Frame"]


class Frame(Mapping):
    """One frame file's particles: attribute name -> NumPy array (views of
    the file's data, read-only), with the frame's ``number`` and ``time`` (s)."""

    def __init__(self, number, time, path, particles):
        self.number = number
        self.time = time
        self.path = path
        self.particles = particles

    @property
    def count(self):
        """The number of particles in the frame."""
        return self.particles.count

    @property
    def units(self):
        """Each attribute's unit ("m", "K", ...)."""
        return self.particles.units

    def __getitem__(self, name):
        return self.particles[name]

    def __iter__(self):
        return iter(self.particles.keys())

    def __len__(self):
        return len(self.particles)

    def copy(self):
        """Every attribute as an array of its own (a dict)."""
        return self.particles.copy()

    def __repr__(self):
        return f"<wisp.Frame {self.number} at t = {self.time:g} s: {self.count} particles>"


class Frames(Sequence):
    """The run's frames in order; ``frames[i]`` reads frame file i when it is
    asked for (nothing is read before), so a long run costs no memory."""

    def __init__(self, numbers, times, paths):
        self.numbers = list(numbers)  # frame numbers, ascending
        self.times = list(times)      # s, of each frame
        self._paths = list(paths)

    def __len__(self):
        return len(self._paths)

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[k] for k in range(*i.indices(len(self)))]
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(f"frame index {i} out of range (the run has {len(self)} frames)")
        return Frame(self.numbers[i], self.times[i], self._paths[i], _wisp.read_frame(self._paths[i]))

    def path(self, i):
        """The file of frame index i (frames/frame_NNNNN.ply)."""
        return self._paths[i]


class Run:
    """A run's folder read back: ``scene`` (the resolved scene, a wisp.Scene),
    ``frames`` (a lazy sequence of Frame), ``stats`` (stats.jsonl, a list of
    dicts, one per frame) and ``dir``."""

    def __init__(self, folder):
        self.dir = folder["dir"]
        self.scene = Scene(folder["scene"])
        self.frames = Frames(folder["frames"], folder["times"], folder["paths"])
        self.stats = []
        path = os.path.join(self.dir, "stats.jsonl")
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                self.stats = [json.loads(line) for line in f if line.strip()]

    def stats_frame(self):
        """stats as a pandas DataFrame, nested values flattened to columns
        ("centroid" is split into centroid_x/_y/_z). Needs pandas."""
        import pandas as pd

        rows = []
        for s in self.stats:
            s = dict(s)
            c = s.pop("centroid", None)
            if isinstance(c, list) and len(c) == 3:
                s["centroid_x"], s["centroid_y"], s["centroid_z"] = c
            rows.append(s)
        return pd.json_normalize(rows)

    def __repr__(self):
        return f"<wisp.Run {self.dir}: {len(self.frames)} frames>"


def read_run(dir):
    """Opens the output folder of a run. Raises InputError when it is not a
    run's folder (no scene.resolved.json or no frames)."""
    return Run(_wisp.open_run(os.fspath(dir)))
