"""flock2.run and a recording Simulation write the command line's files byte for byte."""

import os
import pathlib

import pytest

import flock2
from conftest import QUICK, SMALL, cli

# Everything but the wall clock: summary.csv's last column (wall_s) and the gnuplot scripts,
# which name their own folder.
WALL_CLOCK = {"summary.csv"}
NAMES_THEIR_FOLDER = {".gp"}


def files_of(folder):
    return sorted(str(p.relative_to(folder)) for p in pathlib.Path(folder).rglob("*")
                  if p.is_file())


def without_wall_time(text):
    return "\n".join(line.rsplit(",", 1)[0] for line in text.splitlines())


def assert_same_files(a, b):
    assert files_of(a) == files_of(b)
    for name in files_of(a):
        x, y = (pathlib.Path(a) / name).read_bytes(), (pathlib.Path(b) / name).read_bytes()
        if name in WALL_CLOCK:
            assert without_wall_time(x.decode()) == without_wall_time(y.decode()), name
        elif os.path.splitext(name)[1] in NAMES_THEIR_FOLDER:
            assert x.replace(os.fsencode(a), b"") == y.replace(os.fsencode(b), b""), name
        else:
            assert x == y, name


@pytest.mark.parametrize("fmt", ["csv", "h5md"])
def test_flock2_run_writes_the_command_lines_files_byte_for_byte(tmp_path, fmt):
    sets = SMALL + ["output.trajectory_every=20", f'output.trajectory_format="{fmt}"',
                    "output.observables=true", "output.observables_interval=0.5"]
    cli("run", QUICK, "--quiet", "--threads", "1", "--seed", "3", "--out", tmp_path / "cli",
        "--set", *sets)
    files = flock2.run(QUICK, out=tmp_path / "py", set=sets, seed=3, threads=2)
    trajectory = "trajectory.h5" if fmt == "h5md" else "trajectory.csv"
    assert trajectory in files and files[trajectory].exists()
    assert files.folder == tmp_path / "py"
    assert files.result["steps"] == 200 and not files.result["interrupted"]
    assert {"scene.toml", "series.csv", "summary.csv", "final_state.csv",
            "observables.csv"} <= set(files)
    assert_same_files(tmp_path / "cli", tmp_path / "py")


def test_a_recording_simulation_stepped_in_pieces_writes_the_same_files(tmp_path):
    sets = SMALL + ["output.trajectory_every=10", 'output.trajectory_format="h5md"',
                    "output.energy=true", "output.spectrum=true", "output.spectrum_window=32"]
    cli("run", QUICK, "--quiet", "--threads", "2", "--out", tmp_path / "cli", "--set", *sets)
    scene = flock2.load_scene(QUICK, set=sets)
    with flock2.Simulation(scene, threads=1, out=tmp_path / "py") as sim:
        while sim.steps < sim.planned_steps:
            sim.step(min(37, sim.planned_steps - sim.steps))
    cli_files = set(files_of(tmp_path / "cli"))
    # The command line also draws the figures; a Simulation writes the run's own files.
    figures = {f for f in cli_files if f.endswith((".png", ".gp"))}
    assert set(files_of(tmp_path / "py")) == cli_files - figures
    for name in sorted(cli_files - figures):
        x = (tmp_path / "cli" / name).read_bytes()
        y = (tmp_path / "py" / name).read_bytes()
        if name in WALL_CLOCK:
            assert without_wall_time(x.decode()) == without_wall_time(y.decode())
        else:
            assert x == y, name


def test_run_clears_an_earlier_run_and_names_a_bad_folder(tmp_path):
    out = tmp_path / "again"
    flock2.run(QUICK, out=out, set=SMALL + ["output.trajectory_every=50"], threads=1)
    assert (out / "trajectory.csv").exists()
    files = flock2.run(QUICK, out=out, set=SMALL, threads=1)
    assert files.removed > 0
    assert not (out / "trajectory.csv").exists()  # the earlier run's, gone
    with pytest.raises(ValueError, match="cannot write the output folder"):
        flock2.run(QUICK, out="/proc/flock2-out", set=SMALL)
    with pytest.raises(flock2.SceneError):
        flock2.run(QUICK, out=out, set={"social.fov": 400})
