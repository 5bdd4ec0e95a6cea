"""Shared set-up of the Python tests: the program, the source tree, small scenes, and the
CsvWriter's number format. ctest runs them with PYTHONPATH at the build tree's module."""

import math
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("FLOCK2_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
CLI = os.environ.get("FLOCK2_CLI", str(SOURCE / "build/tools/flock2"))
QUICK = SOURCE / "scenes/quick.toml"

# A short run of the quick scene: 200 birds, 1 s.
SMALL = ["flock.0.count=200", "flock.0.radius=12", "simulation.duration=1",
         "simulation.settle_time=0.5"]


def csv_text(v):
    """A number as flock2's CsvWriter prints it: integers exactly, others with 10 digits."""
    v = float(v)
    if math.isnan(v):
        return "NA"
    if v == math.floor(v) and abs(v) < 1e15:
        return "%.0f" % v
    return "%.10g" % v


def cli(*args, check=True):
    """Runs the flock2 program from the source folder; returns the CompletedProcess."""
    done = subprocess.run([CLI, *map(str, args)], cwd=SOURCE, capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"flock2 {' '.join(map(str, args))}: exit {done.returncode}\n"
                             f"{done.stdout}\n{done.stderr}")
    return done


@pytest.fixture(autouse=True)
def in_source_folder(monkeypatch):
    """Scene paths are given relative to the source folder, as the CLI tests give them."""
    monkeypatch.chdir(SOURCE)
