"""wisp.Scene: a validated scene whose parameters are read and set by their
scene-file keys, ``scene["solver"]["viscosity"]`` or ``scene.solver.viscosity``.

The keys are the resolved scene's (scene.resolved.json, every default
filled in), so they are exactly those of the scene format
(docs/scene-format.md). An assignment is validated as the same value in a
scene file would be: out of range, of the wrong type or under an unknown
key, it raises wisp.SceneError naming the JSON pointer, and the scene keeps
its old value.
"""

import json

from . import _wisp

__all__ = ["Scene", "Section"]


def _escape(key):
    # A JSON pointer token (RFC 6901): composition names may hold '/' or '~'.
    return str(key).replace("~", "~0").replace("/", "~1")


def _is_section(value):
    if isinstance(value, dict):
        return True
    return isinstance(value, list) and any(isinstance(v, (dict, list)) for v in value)


class Section:
    """One object (or array of objects) of a scene, at a JSON pointer.

    Reading a key gives its value (a number, string, bool, or for a vec3 a
    list [x, y, z] that is a copy), or a Section for a nested object.
    Assigning validates and writes the value into the scene.
    """

    __slots__ = ("_scene", "_pointer")

    def __init__(self, scene, pointer):
        object.__setattr__(self, "_scene", scene)
        object.__setattr__(self, "_pointer", pointer)

    @property
    def pointer(self):
        """The JSON pointer of this section ("/solver")."""
        return self._pointer

    def _value(self):
        v = self._scene.to_dict()
        for token in self._pointer.split("/")[1:]:
            token = token.replace("~1", "/").replace("~0", "~")
            v = v[int(token)] if isinstance(v, list) else v[token]
        return v

    def _child(self, key):
        return f"{self._pointer}/{_escape(key)}"

    def __getitem__(self, key):
        v = self._value()
        try:
            item = v[key]
        except (KeyError, IndexError, TypeError):
            raise KeyError(f"{self._child(key)}: no such key in the resolved scene") from None
        if isinstance(v, list) and key < 0:
            key += len(v)
        return Section(self._scene, self._child(key)) if _is_section(item) else item

    def __setitem__(self, key, value):
        self._scene.set(self._child(key), value)

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self[name]
        except KeyError as e:
            raise AttributeError(str(e)) from None

    def __setattr__(self, name, value):
        if name.startswith("_"):
            raise AttributeError(f"{name}: not a scene key")
        self[name] = value

    def __dir__(self):
        v = self._value()
        return sorted(set(v.keys()) | {"pointer", "to_dict", "keys", "items"}) if isinstance(v, dict) else []

    def __iter__(self):
        v = self._value()
        return iter(list(v.keys()) if isinstance(v, dict) else range(len(v)))

    def __len__(self):
        return len(self._value())

    def __contains__(self, key):
        v = self._value()
        return key in v if isinstance(v, dict) else isinstance(key, int) and -len(v) <= key < len(v)

    def keys(self):
        """The keys (an array section: its indices)."""
        return list(iter(self))

    def items(self):
        """(key, value) pairs, values as __getitem__ gives them."""
        return [(k, self[k]) for k in self]

    def to_dict(self):
        """This section's resolved values as plain dicts and lists (a copy)."""
        return json.loads(json.dumps(self._value()))

    def __eq__(self, other):
        if isinstance(other, Section):
            other = other.to_dict()
        return self.to_dict() == other

    __hash__ = None

    def __repr__(self):
        return f"<wisp.Section {self._pointer}: {json.dumps(self._value())}>"


class Scene:
    """A validated scene. Make one with Scene.load(path) or Scene.from_dict(d).

    ``scene["solver"]["viscosity"]``, ``scene.solver.viscosity``: read a
    parameter by its key; assign to set it (validated, SceneError on a bad
    value). ``scene.to_dict()``: the resolved scene.
    """

    __slots__ = ("_core", "_cache")

    def __init__(self, core):
        object.__setattr__(self, "_core", core)
        object.__setattr__(self, "_cache", None)

    @classmethod
    def load(cls, path):
        """Reads and validates a scene file (JSON) and builds its colliders,
        as ``wisp validate`` does. Raises SceneError (with its pointer, or
        line and column) for a bad scene, the CLI's message as its text."""
        return cls(_wisp.Scene.load(str(path)))

    @classmethod
    def from_dict(cls, d, origin="<dict>"):
        """Validates a scene given as a dict (the scene file's JSON as Python
        values); ``origin`` names it in errors."""
        return cls(_wisp.Scene.parse(json.dumps(d), origin))

    @classmethod
    def from_json(cls, text, origin="<string>"):
        """Validates scene text (JSON); ``origin`` names it in errors."""
        return cls(_wisp.Scene.parse(text, origin))

    @property
    def origin(self):
        """Where the scene came from: its file's path, or "<dict>"."""
        return self._core.origin

    @property
    def name(self):
        """The scene's name (its "name" key)."""
        return self._core.name

    def to_dict(self):
        """The resolved scene (every default filled in): the content of the
        scene.resolved.json a run of it writes. Its values are a copy."""
        if self._cache is None:
            object.__setattr__(self, "_cache", json.loads(self._core.to_json()))
        return json.loads(json.dumps(self._cache))

    def to_json(self):
        """The resolved scene as text, byte for byte as scene.resolved.json holds it."""
        return self._core.to_json()

    def set(self, pointer, value):
        """Sets the value at a JSON pointer ("/solver/viscosity"), validated
        as in a scene file; SceneError (naming the pointer) when refused."""
        self._core.set(pointer, json.dumps(value))
        object.__setattr__(self, "_cache", None)

    def copy(self):
        """An independent copy (setting a value in one leaves the other)."""
        return Scene(self._core.copy())

    def _root(self):
        return Section(self, "")

    def __getitem__(self, key):
        return self._root()[key]

    def __setitem__(self, key, value):
        self._root()[key] = value

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self._root(), name)

    def __setattr__(self, name, value):
        if name.startswith("_") or name in ("origin",):
            raise AttributeError(f"{name}: not a scene key")
        self._root()[name] = value

    def __dir__(self):
        return sorted(set(self._root().keys()) | {"load", "from_dict", "from_json", "to_dict", "to_json", "set",
                                                  "copy", "origin", "name"})

    def __iter__(self):
        return iter(self._root())

    def __contains__(self, key):
        return key in self._root()

    def __repr__(self):
        return f"<wisp.Scene {self.name!r} from {self.origin}>"
