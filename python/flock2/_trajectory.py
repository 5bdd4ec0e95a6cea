"""Reading a run's trajectory, H5MD or CSV, into NumPy arrays."""

import os

from . import _flock2


def read_trajectory(path, group="birds"):
    """Reads a trajectory into NumPy arrays: ``trajectory.h5`` (H5MD, README "Python") or
    ``trajectory.csv``, told apart by the file's first bytes; a run folder reads the one it
    holds (trajectory.h5 first). A ``.partial`` file of a run that was killed reads up to its
    last whole frame.

    Returns a dict of F frames of N birds:

    - ``step``: (F,) int64, the step of each frame; ``time``: (F,) float64 [s];
    - ``position``: (F, N, 3) [m]; ``velocity``: (F, N, 3) [m/s], world frame, y up;
    - ``orientation``: (F, N, 4) unit quaternions body -> world, w x y z;
    - ``angular_velocity``: (F, N, 3) [rad/s], world frame;

    and for H5MD also ``box_edges`` (3,) [m], ``periodic`` (3 bools, x y z) and ``scene`` (the
    resolved scene the run wrote, TOML text). H5MD values are the run's doubles; CSV values
    have the 10 significant digits the CSV keeps. ``group`` is the H5MD particles group.
    Raises RuntimeError naming the file for what it cannot read.
    """
    path = os.fspath(path)
    if os.path.isdir(path):
        for name in ("trajectory.h5", "trajectory.h5.partial", "trajectory.csv",
                     "trajectory.csv.partial"):
            candidate = os.path.join(path, name)
            if os.path.exists(candidate):
                path = candidate
                break
        else:
            raise FileNotFoundError(
                f"{path}: no trajectory.h5 or trajectory.csv (run with "
                "output.trajectory_every > 0)")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    if _flock2.is_hdf5_file(path):
        return _flock2.read_h5md(path, group)
    return _flock2.read_csv_trajectory(path)
