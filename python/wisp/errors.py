"""wisp's errors as exceptions: one class per kind of error the library
reports (the CLI's exit codes 2, 3 and 4), and SceneError for a scene that
does not validate.

Every wisp exception's message is the line ``wisp`` prints after
``wisp: error:``; ``where`` and ``message`` hold its two halves.
"""

import re

__all__ = ["Error", "InputError", "SceneError", "DivergedError", "OutputError", "SimulationWarning"]


class Error(Exception):
    """A wisp error: ``str(e)`` is the CLI's message, ``where: message``.

    ``kind`` names the library's Error::Kind ("invalid_input", "diverged",
    "io"); ``where`` is a path, "file:line:column" or "file: /json/pointer"
    (may be empty); ``message`` says what is wrong and what was expected.
    """

    kind = ""

    def __init__(self, where="", message=""):
        self.where = where
        self.message = message
        super().__init__(f"{where}: {message}" if where else message)


class InputError(Error, ValueError):
    """A scene, argument or folder is wrong (``wisp`` exits with 2)."""

    kind = "invalid_input"


class SceneError(InputError):
    """A scene that does not validate, or a value refused on assignment.

    ``pointer`` is the JSON pointer of the bad value ("/solver/viscosity"),
    ``line`` and ``column`` the position of a JSON syntax error in the file;
    each is None where the error does not have it.
    """

    def __init__(self, where="", message="", pointer=None, line=None, column=None):
        super().__init__(where, message)
        self.pointer = pointer
        self.line = line
        self.column = column


class DivergedError(Error, RuntimeError):
    """The simulation blew up (``wisp`` exits with 3); the frames written
    before it are whole."""

    kind = "diverged"


class OutputError(Error, OSError):
    """An output could not be written or a file read (``wisp`` exits with 4)."""

    kind = "io"

    def __init__(self, where="", message=""):
        Error.__init__(self, where, message)

    def __str__(self):
        return self.args[0] if self.args else ""


class SimulationWarning(UserWarning):
    """What the simulation or the run warns of (``wisp: warning:`` in the CLI)."""


_CLASSES = {"invalid_input": InputError, "diverged": DivergedError, "io": OutputError}


def _from_error(kind, where, message, origin):
    """The exception for a library Error (called by the compiled module).
    With `origin` (the scene's path or "<dict>"), an invalid input is a
    SceneError located by what follows the origin in `where`."""
    if kind == "invalid_input" and origin and (where == origin or where.startswith(origin + ":")):
        rest = where[len(origin):]
        pointer = line = column = None
        if rest.startswith(": /") or rest == ": /":
            pointer = rest[2:]
        else:
            m = re.fullmatch(r":(\d+):(\d+)", rest)
            if m:
                line, column = int(m.group(1)), int(m.group(2))
        return SceneError(where, message, pointer, line, column)
    return _CLASSES.get(kind, Error)(where, message)
