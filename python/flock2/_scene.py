"""Scenes: loading a scene file with overrides, as ``flock2 run`` does."""

import math
import os
import tomllib
import warnings
from collections.abc import Mapping

from . import _flock2

SceneError = _flock2.SceneError
SceneError.__module__ = "flock2"
SceneError.__doc__ = """A scene that cannot run.

``str(error)`` is the text ``flock2 run`` prints after ``error:``, one problem a line, each
``file:line:column: [table] key: what was expected, what was found`` (with a suggestion for a
misspelt key); ``error.messages`` is the list of those lines."""


def _toml_value(value):
    """The TOML text of a Python value: bool, int, float, str, or a list of them."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"{value!r} is not a finite number")
        return repr(value)
    if isinstance(value, str):
        escaped = value.replace("\\", "\\\\").replace('"', '\\"')
        return f'"{escaped}"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if hasattr(value, "tolist"):  # a NumPy scalar or array
        return _toml_value(value.tolist())
    raise TypeError(f"cannot write {type(value).__name__} as a scene value")


def overrides(set=None, seed=None):
    """The ``--set`` strings of ``set`` and ``seed``.

    ``set`` is a mapping of dotted key paths to values (``{"social.boundary": 0,
    "flock.0.count": 500, "world.wind": [2, 0, 0], "output.trajectory_format": "h5md"}``)
    or an iterable of ``"key=value"`` strings in TOML syntax, exactly as ``--set`` takes them.
    ``seed`` (an integer >= 0, or None to keep the scene's) becomes ``simulation.seed``.
    """
    out = []
    if set is not None:
        if isinstance(set, str):
            raise TypeError('set: give a dict {"key": value} or a list of "key=value" strings')
        if isinstance(set, Mapping):
            out += [f"{key}={_toml_value(value)}" for key, value in set.items()]
        else:
            out += [str(s) for s in set]
    if seed is not None:
        if int(seed) != seed or seed < 0:
            raise ValueError(f"seed: expected an integer >= 0, got {seed!r}")
        out.append(f"simulation.seed={int(seed)}")
    return out


class Scene:
    """A loaded and checked scene: every table of the file with its defaults filled in.

    Made by :func:`load_scene` or :func:`parse_scene`. ``scene["social.fov"]`` reads a value of
    the resolved scene (units as in the file: SI, angles in degrees); ``scene.resolved`` is the
    resolved scene as TOML, the ``scene.toml`` a run writes.
    """

    def __init__(self, native):
        self._native = native

    @property
    def source(self):
        """The file the scene came from ("" for text)."""
        return self._native.source

    @property
    def overrides(self):
        """The ``key=value`` overrides applied to it, in order."""
        return list(self._native.overrides)

    @property
    def warnings(self):
        """What the loader accepted but doubts (``file:line:col: ...`` lines)."""
        return list(self._native.warnings)

    @property
    def bird_count(self):
        """Birds of every [[flock]] entry together."""
        return self._native.bird_count

    @property
    def flock_counts(self):
        """Birds of each [[flock]] entry, in file order (bird i belongs to the entry whose range
        of indices holds it)."""
        return list(self._native.flock_counts)

    @property
    def dt(self):
        """The step [s] (simulation.dt)."""
        return self._native.dt

    @property
    def duration(self):
        """Simulated time of a run [s] (simulation.duration)."""
        return self._native.duration

    @property
    def settle_time(self):
        """Time before measurements count [s] (simulation.settle_time)."""
        return self._native.settle_time

    @property
    def seed(self):
        """The random seed of the spawns (simulation.seed)."""
        return self._native.seed

    @property
    def steps(self):
        """The run's steps: round(duration / dt)."""
        return round(self.duration / self.dt)

    @property
    def resolved(self):
        """The resolved scene as TOML: every key, doubles that round-trip, the program version.
        Loading it reproduces the run bit for bit."""
        return self._native.resolved

    def values(self):
        """The resolved scene as nested dicts and lists (tomllib's reading of ``resolved``)."""
        return tomllib.loads(self.resolved)

    def __getitem__(self, path):
        """The value at a dotted key path of the resolved scene: ``scene["world.max"]``,
        ``scene["flock.0.count"]``."""
        node = self.values()
        for part in path.split("."):
            try:
                node = node[int(part)] if isinstance(node, list) else node[part]
            except (KeyError, IndexError, ValueError):
                raise KeyError(f"{path}: no such key in the resolved scene") from None
        return node

    def __repr__(self):
        return (f"<flock2.Scene {self.source or 'text'}: {self.bird_count} birds, "
                f"{self.duration:g} s at dt {self.dt:g} s, seed {self.seed}>")


def _warn(scene):
    for w in scene.warnings:
        warnings.warn(w, stacklevel=3)
    return scene


def load_scene(path, set=None, seed=None):
    """Loads the scene file ``path`` (TOML) with overrides, as ``flock2 run PATH --set ...
    --seed SEED`` does.

    ``set``: a dict of dotted key paths to values, or a list of ``"key=value"`` strings (see
    :func:`overrides`); ``seed``: the random seed, or None for the scene's. Returns a
    :class:`Scene`. Raises :class:`SceneError`, whose text is the command line's
    (``file:line:column: [table] key: ...``), when the scene cannot run. The loader's warnings
    (an angle that looks like radians, a settle time moved for a short run) are issued as
    Python warnings.
    """
    return _warn(Scene(_flock2.load_scene(os.fspath(path), overrides(set, seed))))


def parse_scene(text, name="scene.toml", set=None, seed=None):
    """Like :func:`load_scene`, for scene text; ``name`` stands for the file in messages.
    Relative mesh paths are taken from the working folder."""
    return _warn(Scene(_flock2.parse_scene(text, name, overrides(set, seed))))
