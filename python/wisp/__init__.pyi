# Type stubs of the wisp package (docs/python.md). Units are SI: m, s, kg, K, Pa.
import os
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any, overload

import numpy as np
import numpy.typing as npt

__version__: str
# The stages of a step, in order: the keys of World.profile and of a run's profile.
stage_names: tuple[str, ...]

_Path = str | os.PathLike[str]

# --- Errors (wisp/errors.py) ---------------------------------------------------

class Error(Exception):
    """A wisp error; str(e) is the CLI's message after "wisp: error: "."""
    kind: str      # "invalid_input", "diverged" or "io"
    where: str     # a path, "file:line:column" or "file: /json/pointer"; may be empty
    message: str   # what is wrong and what was expected
    def __init__(self, where: str = ..., message: str = ...) -> None: ...

class InputError(Error, ValueError):
    """A scene, argument or folder is wrong (the CLI exits with 2)."""

class SceneError(InputError):
    """A scene that does not validate, or a value refused on assignment."""
    pointer: str | None   # JSON pointer of the bad value, "/solver/viscosity"
    line: int | None      # of a JSON syntax error, from 1
    column: int | None    # of a JSON syntax error, from 1
    def __init__(self, where: str = ..., message: str = ..., pointer: str | None = ..., line: int | None = ...,
                 column: int | None = ...) -> None: ...

class DivergedError(Error, RuntimeError):
    """The simulation blew up (the CLI exits with 3); earlier frames are whole."""

class OutputError(Error, OSError):
    """An output could not be written or a file read (the CLI exits with 4)."""

class SimulationWarning(UserWarning):
    """What the simulation or the run warns of ("wisp: warning:" in the CLI)."""

# --- Scenes (wisp/scene.py) ------------------------------------------------------

_Value = bool | int | float | str | list[Any] | dict[str, Any] | None

class Section:
    """One object (or array of objects) of a scene at a JSON pointer; keys read
    and set as in the scene file (docs/scene-format.md), validated on assignment."""
    @property
    def pointer(self) -> str:
        """The JSON pointer of this section ("/solver")."""
    def __getitem__(self, key: str | int) -> Any: ...
    def __setitem__(self, key: str | int, value: _Value) -> None: ...
    def __getattr__(self, name: str) -> Any: ...
    def __setattr__(self, name: str, value: _Value) -> None: ...
    def __iter__(self) -> Iterator[str | int]: ...
    def __len__(self) -> int: ...
    def __contains__(self, key: object) -> bool: ...
    def keys(self) -> list[str | int]: ...
    def items(self) -> list[tuple[str | int, Any]]: ...
    def to_dict(self) -> Any:
        """This section's resolved values as plain dicts and lists (a copy)."""

class Scene:
    """A validated scene: Scene.load(path) or Scene.from_dict(d).
    scene["solver"]["viscosity"] or scene.solver.viscosity reads a key; an
    assignment sets it, validated as in a scene file (SceneError otherwise)."""
    @classmethod
    def load(cls, path: _Path) -> Scene:
        """Reads and validates a scene file and builds its colliders, as
        `wisp validate` does. SceneError for a bad scene."""
    @classmethod
    def from_dict(cls, d: Mapping[str, Any], origin: str = "<dict>") -> Scene:
        """Validates a scene given as a dict; `origin` names it in errors."""
    @classmethod
    def from_json(cls, text: str, origin: str = "<string>") -> Scene:
        """Validates scene text (JSON); `origin` names it in errors."""
    @property
    def origin(self) -> str:
        """The scene file's path, or "<dict>"."""
    @property
    def name(self) -> str:
        """The scene's "name"."""
    def to_dict(self) -> dict[str, Any]:
        """The resolved scene (every default filled in): scene.resolved.json's content."""
    def to_json(self) -> str:
        """The resolved scene's text, byte for byte as scene.resolved.json holds it."""
    def set(self, pointer: str, value: _Value) -> None:
        """Sets the value at a JSON pointer, validated; SceneError naming it when refused."""
    def copy(self) -> Scene:
        """An independent copy."""
    def __getitem__(self, key: str) -> Any: ...
    def __setitem__(self, key: str, value: _Value) -> None: ...
    def __getattr__(self, name: str) -> Any: ...
    def __setattr__(self, name: str, value: _Value) -> None: ...
    def __iter__(self) -> Iterator[str]: ...
    def __contains__(self, key: object) -> bool: ...

# --- Particles and the World -------------------------------------------------------

class Particles:
    """Attribute name -> read-only NumPy array (float32, uint32 or uint8) viewing
    the engine's memory without copying. A World's arrays are valid until its
    next step; copy() keeps them."""
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
    def __contains__(self, name: str) -> bool: ...
    def __len__(self) -> int:
        """The number of attributes."""
    def __iter__(self) -> Iterator[str]: ...
    def keys(self) -> list[str]:
        """The attribute names in registry order (x y z vx vy vz density pressure
        temperature age composition id lifetime, then the scene's own)."""
    @property
    def count(self) -> int:
        """The number of particles."""
    @property
    def units(self) -> dict[str, str]:
        """Each attribute's unit: "m", "m/s", "kg/m^3", "Pa", "K", "s"; "1" for fractions; "" for ids."""
    @property
    def exported(self) -> list[str]:
        """The attributes frame files hold, in their order."""
    def copy(self) -> dict[str, npt.NDArray[Any]]:
        """Every attribute as an array of its own."""

class World:
    """A simulation of a scene, stepped from Python; World(scene, threads=None)
    is its state at t = 0 (frame 0). Stepped to k / output.fps it holds exactly
    what `wisp run` writes as frame k, for any thread count."""
    scene: Scene
    def __init__(self, scene: Scene, threads: int | None = None) -> None: ...
    def step(self, dt: float) -> None:
        """One time step of dt seconds; DivergedError when the simulation blows up."""
    def advance_to(self, t: float) -> None:
        """Steps until time == t seconds exactly, within the time-step limit;
        Ctrl-C stops it after the current step (KeyboardInterrupt)."""
    def stable_dt(self) -> float:
        """The largest stable time step now (s)."""
    def set_scene(self, scene: Scene) -> None:
        """Goes on under another scene's parameters; the particles and emitters carry over."""
    @property
    def time(self) -> float:
        """Simulated time (s)."""
    @property
    def step_count(self) -> int:
        """Steps since t = 0."""
    @property
    def last_dt(self) -> float:
        """The last step's length (s)."""
    @property
    def profile(self) -> dict[str, float]:
        """Wall seconds per stage (wisp.stage_names), summed over steps."""
    def reset_profile(self) -> None: ...
    @property
    def warnings(self) -> list[str]:
        """What the simulation warned of so far, oldest first."""
    @property
    def particles(self) -> Particles:
        """The particles, as NumPy views valid until the next step."""
    @property
    def mean_neighbours(self) -> float:
        """Mean neighbour count of the last density pass."""
    @property
    def memory_bytes(self) -> int:
        """Bytes held: particle attributes, grid and scratch."""
    def save_state(self) -> bytes:
        """The complete state, for load_state()."""
    def load_state(self, state: bytes) -> None:
        """Continues exactly from a save_state() of a World of the same scene."""

# --- Runs -------------------------------------------------------------------------

def run(scene: Scene | _Path, out: _Path, frames: int | None = None, threads: int | None = None,
        progress: Callable[[dict[str, Any]], object] | None = None, *, checkpoint_every: int | None = None,
        resume: bool = False, force: bool = False) -> dict[str, Any]:
    """`wisp run SCENE --out OUT`: the same files, byte for byte. progress(dict)
    after each frame (frame, frames, time s, end_time s, particles, steps,
    wall_seconds). Returns out, frames_written, resumed_from, steps,
    wall_seconds, profile, warnings. Raises InputError, DivergedError or
    OutputError; Ctrl-C stops with a checkpoint (resume=True continues)."""

class Frame(Mapping[str, npt.NDArray[Any]]):
    """One frame file's particles (read-only NumPy arrays by attribute name)."""
    number: int   # the frame number
    time: float   # s
    path: str
    particles: Particles
    @property
    def count(self) -> int: ...
    @property
    def units(self) -> dict[str, str]: ...
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def copy(self) -> dict[str, npt.NDArray[Any]]: ...

class Frames(Sequence[Frame]):
    """A run's frames; each file is read when its item is asked for."""
    numbers: list[int]   # frame numbers, ascending
    times: list[float]   # s
    @overload
    def __getitem__(self, i: int) -> Frame: ...
    @overload
    def __getitem__(self, i: slice) -> list[Frame]: ...
    def __len__(self) -> int: ...
    def path(self, i: int) -> str: ...

class Run:
    """A run's folder read back."""
    dir: str
    scene: Scene                 # from scene.resolved.json
    frames: Frames
    stats: list[dict[str, Any]]  # stats.jsonl, one dict per frame
    def stats_frame(self) -> Any:
        """stats as a pandas DataFrame (needs pandas)."""

def read_run(dir: _Path) -> Run:
    """Opens a run's output folder; InputError when it is not one."""
