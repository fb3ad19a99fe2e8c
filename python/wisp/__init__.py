"""wisp: the SPH smoke simulator from Python (docs/python.md).

    import wisp
    scene = wisp.Scene.load("scenes/default.json")
    scene.solver.viscosity = 0.02          # validated as in a scene file
    world = wisp.World(scene)
    world.advance_to(1.0)                   # s
    T = world.particles["temperature"]     # K, a NumPy view, no copy
    wisp.run(scene, "out/default")          # what `wisp run` writes
    run = wisp.read_run("out/default")      # frames, stats, resolved scene

Units are SI throughout: m, s, kg, K, Pa.
"""

import os

from . import _wisp
from .errors import DivergedError, Error, InputError, OutputError, SceneError, SimulationWarning
from .read_run import Frame, Frames, Run, read_run
from .scene import Scene, Section

__version__ = _wisp.version
Particles = _wisp.Particles

__all__ = ["Scene", "Section", "World", "Particles", "run", "read_run", "Run", "Frames", "Frame", "Error",
           "InputError", "SceneError", "DivergedError", "OutputError", "SimulationWarning", "stage_names"]

# The stages of a step, in order: the keys of World.profile.
stage_names = ("emit", "grid", "density", "pressure", "forces", "integrate", "collide", "retire")


class World:
    """A simulation of a scene, stepped from Python.

    World(scene, threads=None): the scene's state at t = 0 (frame 0).
    ``threads``: worker threads (None: every core); results do not depend on
    it. A World stepped to frame k's time (k / output.fps) holds exactly
    what ``wisp run`` writes as frame k.
    """

    __slots__ = ("_core", "scene")

    def __init__(self, scene, threads=None):
        self._core = _wisp.World(scene, threads)
        self.scene = scene  # the Scene it was built from (later edits to it do not reach the world)

    def step(self, dt):
        """Advances by one time step of dt seconds (emit, grid, density,
        pressure, forces, integrate, collide, retire). dt should not exceed
        stable_dt(). Raises DivergedError when the simulation blows up."""
        self._core.step(dt)

    def advance_to(self, t):
        """Steps until time == t seconds exactly, each step within the
        scene's time-step limit, as ``wisp run`` steps between frames.
        Ctrl-C stops it after the current step (KeyboardInterrupt); the
        world is whole and can go on."""
        self._core.advance_to(t)

    def stable_dt(self):
        """The largest stable time step for the current state (s)."""
        return self._core.stable_dt()

    def set_scene(self, scene):
        """Goes on under another scene's parameters (a viscosity, a
        temperature changed mid-run): the particles and the emitters' state
        carry over, as from a checkpoint. The scene must keep the emitters
        and the particle attributes (InputError otherwise). The profile
        starts again from zero."""
        self._core.set_scene(scene)
        self.scene = scene

    @property
    def time(self):
        """Simulated time (s)."""
        return self._core.time

    @property
    def step_count(self):
        """Steps taken since t = 0."""
        return self._core.step_count

    @property
    def last_dt(self):
        """The last step's length (s); 0 before the first."""
        return self._core.last_dt

    @property
    def profile(self):
        """Seconds of wall time spent in each stage of the step (keys:
        wisp.stage_names), summed over the steps since the start or
        reset_profile()."""
        return self._core.profile

    def reset_profile(self):
        """Starts the profile again from zero."""
        self._core.reset_profile()

    @property
    def warnings(self):
        """What the simulation warned of so far (reaching
        solver.max_particles), oldest first."""
        return self._core.warnings

    @property
    def particles(self):
        """The particles: attribute name -> NumPy array viewing the engine's
        memory (no copy), valid until the next step; particles.copy() keeps
        them. Sorted by grid cell: follow a particle by its "id"."""
        return self._core.particles

    @property
    def mean_neighbours(self):
        """Mean neighbour count of the last density pass (the particle included)."""
        return self._core.mean_neighbours

    @property
    def memory_bytes(self):
        """Bytes the world holds: particle attributes, grid and step scratch."""
        return self._core.memory_bytes

    def save_state(self):
        """The complete state (bytes), which load_state() of a World of the
        same scene continues from exactly."""
        return self._core.save_state()

    def load_state(self, state):
        """Replaces the state with one save_state() made for the same scene."""
        self._core.load_state(state)

    def __repr__(self):
        return f"<wisp.World t = {self.time:g} s, {self.step_count} steps, {self.particles.count} particles>"


def run(scene, out, frames=None, threads=None, progress=None, *, checkpoint_every=None, resume=False, force=False):
    """Runs a scene to its outputs in folder ``out``, as ``wisp run SCENE
    --out OUT`` does: frames/, previews/, stats.jsonl, scene.resolved.json,
    checkpoints/ and the scene's exports, byte for byte the same.

    frames: the last frame number (overrides output.frames).
    threads: worker threads (None: every core).
    progress: called after each frame with a dict: frame, frames, time (s),
        end_time (s), particles, steps, wall_seconds.
    checkpoint_every: overrides output.checkpoint_every (0: none).
    resume: continue the run in ``out`` from its last good checkpoint.
    force: override the refusals that guard a run (see ``wisp run --help``).

    Returns a dict: out, frames_written, resumed_from, steps, wall_seconds,
    profile (seconds per stage), warnings. Raises InputError (the scene is
    refused, the folder holds files wisp did not write), DivergedError (the
    simulation blew up; the frames before it are whole) or OutputError (an
    output could not be written). The warnings are also issued as
    SimulationWarning. Ctrl-C (or an exception raised by ``progress``) stops
    the run after its current step with a checkpoint, then raises that
    exception; ``resume=True`` continues it.
    """
    if isinstance(scene, (str, os.PathLike)):
        scene = Scene.load(scene)
    return _wisp.run(scene, os.fspath(out), frames, checkpoint_every, threads, progress, resume, force)
