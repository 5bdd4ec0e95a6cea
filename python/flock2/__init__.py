"""flock2: the Flock2 orientation-based flocking model (Hoetzlein 2024) on Bullet, from Python.

The same library as the ``flock2`` program: a run from Python and from the command line with
the same scene and seed write the same files, byte for byte. Units are SI (angles in scene
files in degrees); world y is up. ::

    import flock2
    scene = flock2.load_scene("scenes/quick.toml", set={"flock.0.count": 500}, seed=2)
    with flock2.Simulation(scene) as sim:     # records nothing unless out= is given
        sim.step(200)                          # 1 s at dt 5 ms, the GIL released
        print(sim.time, sim.metrics()["polarization"], sim.positions.mean(axis=0))
    files = flock2.run("scenes/quick.toml", out="out/quick", set={"simulation.duration": 5})
    traj = flock2.read_trajectory("out/run-with-trajectory")   # NumPy arrays, H5MD or CSV

Contents: :func:`load_scene`, :func:`parse_scene`, :class:`Scene`, :class:`SceneError`;
:class:`Simulation`, :class:`NonFiniteError`; :func:`run`; :func:`read_trajectory`;
:func:`field_observables`, :func:`flock_metrics`, :func:`spectrum`, :func:`spectral_events`,
:func:`observable_columns`, :func:`series_columns`.
"""

import os
import pathlib

from . import _flock2
from ._analysis import (field_observables, flock_metrics, observable_columns, series_columns,
                        spectral_events, spectrum)
from ._scene import Scene, SceneError, load_scene, overrides, parse_scene
from ._simulation import NonFiniteError, Simulation
from ._trajectory import read_trajectory

__version__ = _flock2.__version__
#: The git commit the module was built from.
commit = _flock2.commit


class RunFiles(dict):
    """What :func:`run` returns: the run's files as a dict of name -> pathlib.Path, in the
    order the README lists them (``frames`` is the folder of rendered PNGs), with ``folder``
    (the output folder), ``result`` (as :attr:`Simulation.result`) and ``removed`` (files of an
    earlier run removed from the folder first)."""

    folder: pathlib.Path
    result: dict
    removed: int


def run(path, out=None, set=None, seed=None, threads=None):
    """Runs a scene to its end as ``flock2 run PATH --out OUT --set ... --seed SEED --threads
    THREADS`` does: the folder is cleared of an earlier run's files, every output is written
    (the same bytes as the command line's), then series.png, world.png and the spectrum
    figures (gnuplot) and video.mp4 (ffmpeg, with output.render) are made.

    ``path``: the scene file; ``out``: the output folder (default ``out/<scene name>``, as the
    command line); ``set`` and ``seed``: overrides (:func:`load_scene`); ``threads``: OpenMP
    threads (None: every core; results do not depend on it). Returns :class:`RunFiles`.

    Raises :class:`SceneError` for a bad scene, ValueError for an output folder that cannot be
    written, :class:`NonFiniteError` if the run diverges (the streamed outputs end at their
    last whole row). Ctrl-C stops it after the current step with the final state written and
    every file closed (no summary.csv, as for an interrupted command line run), then raises
    KeyboardInterrupt. The GIL is released while it flies.
    """
    path = os.fspath(path)
    scene = load_scene(path, set=set, seed=seed)
    folder = pathlib.Path(out) if out is not None else pathlib.Path("out") / pathlib.Path(path).stem
    done = _flock2.run(scene._native, path, os.fspath(folder), threads)
    files = RunFiles()
    for name in done["files"]:
        if name.startswith("frames/"):
            files["frames"] = folder / "frames"
        else:
            files[name] = folder / name
    files.folder = folder
    files.result = done["result"]
    files.removed = done["removed"]
    return files


__all__ = [
    "Scene", "SceneError", "load_scene", "parse_scene", "overrides", "Simulation",
    "NonFiniteError", "run", "RunFiles", "read_trajectory", "field_observables", "flock_metrics",
    "spectrum", "spectral_events", "observable_columns", "series_columns", "commit",
]
