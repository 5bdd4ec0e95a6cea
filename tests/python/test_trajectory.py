"""H5MD trajectories: h5py reads them, their values are the CSV trajectory's, the layout is
H5MD's, read_trajectory reads both formats, and an interrupted run leaves a readable file."""

import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

import flock2
from conftest import CLI, QUICK, SMALL, SOURCE, cli, csv_text

TRAJECTORY = SMALL + ["output.trajectory_every=20"]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The same run with a CSV and with an H5MD trajectory."""
    base = tmp_path_factory.mktemp("traj")
    cli("run", QUICK, "--quiet", "--threads", "1", "--out", base / "csv", "--set", *TRAJECTORY)
    cli("run", QUICK, "--quiet", "--threads", "2", "--out", base / "h5", "--set", *TRAJECTORY,
        'output.trajectory_format="h5md"')
    return base / "csv", base / "h5"


def test_h5py_reads_the_h5md_file_and_its_values_are_the_csv_trajectorys(runs):
    csv, h5 = runs
    with h5py.File(h5 / "trajectory.h5", "r") as f:
        birds = f["particles/birds"]
        step = birds["position/step"][()]
        t = birds["position/time"][()]
        p = birds["position/value"][()]
        v = birds["velocity/value"][()]
        q = birds["orientation/value"][()]
        w = birds["angular_velocity/value"][()]
    assert p.shape == (11, 200, 3) and q.shape == (11, 200, 4)
    assert list(step) == list(range(0, 201, 20))
    lines = (csv / "trajectory.csv").read_text().splitlines()[1:]
    assert len(lines) == 11 * 200
    k = 0
    for frame in range(11):
        for i in range(200):
            values = [step[frame], t[frame], i, *p[frame, i], *v[frame, i], *q[frame, i],
                      *w[frame, i]]
            assert ",".join(csv_text(x) for x in values) == lines[k], (frame, i)
            k += 1


def test_the_file_has_the_h5md_layout_units_and_box(runs):
    _, h5 = runs
    with h5py.File(h5 / "trajectory.h5", "r") as f:
        assert list(f["h5md"].attrs["version"]) == [1, 1]
        assert f["h5md/author"].attrs["name"]
        assert f["h5md/creator"].attrs["name"] == b"flock2"
        assert f["h5md/modules/units"].attrs["system"] == "SI"
        box = f["particles/birds/box"]
        assert box.attrs["dimension"] == 3
        assert [b.decode() for b in box.attrs["boundary"]] == ["periodic", "none", "periodic"]
        assert list(box["edges"][()]) == [200.0, 150.0, 200.0]
        assert box["edges"].attrs["unit"] == "m"
        birds = f["particles/birds"]
        assert birds["position/value"].attrs["unit"] == "m"
        assert birds["velocity/value"].attrs["unit"] == "m s-1"
        assert birds["angular_velocity/value"].attrs["unit"] == "rad s-1"
        assert birds["position/time"].attrs["unit"] == "s"
        assert birds["velocity/step"] == birds["position/step"]  # hard links: one dataset
        value = birds["position/value"]
        assert value.chunks == (1, 200, 3)
        assert value.compression == "gzip" and value.shuffle
        assert list(birds["species"][()]) == [0] * 200
        assert "[simulation]" in f["parameters/scene"][()].decode()


def test_read_trajectory_reads_both_formats(runs):
    csv, h5 = runs
    a = flock2.read_trajectory(h5)  # a run folder: its trajectory.h5
    b = flock2.read_trajectory(csv / "trajectory.csv")
    assert a["position"].shape == b["position"].shape == (11, 200, 3)
    assert list(a["step"]) == list(b["step"])
    assert np.allclose(a["time"], b["time"], rtol=1e-12)  # the CSV's has 10 digits
    for key in ("position", "velocity", "orientation", "angular_velocity"):
        assert np.allclose(a[key], b[key], rtol=1e-9, atol=1e-12), key
    assert list(a["periodic"]) == [True, False, True]
    assert a["scene"] == (h5 / "scene.toml").read_text()
    with pytest.raises(FileNotFoundError):
        flock2.read_trajectory(SOURCE / "scenes")


def frames_of(path):
    with h5py.File(path, "r") as f:
        p = f["particles/birds/position/value"]
        return p.shape[0], f["particles/birds/position/step"][()], p[()]


def test_a_killed_command_line_run_leaves_a_readable_file_of_whole_frames(tmp_path):
    out = tmp_path / "killed"
    run = subprocess.Popen(
        [CLI, "run", str(QUICK), "--quiet", "--threads", "1", "--out", str(out), "--set",
         "flock.0.count=300", "simulation.duration=600", "output.trajectory_every=5",
         'output.trajectory_format="h5md"'], cwd=SOURCE, stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL)
    partial = out / "trajectory.h5.partial"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        time.sleep(0.5)
        if partial.exists() and partial.stat().st_size > 200_000:
            break
    run.send_signal(signal.SIGKILL)  # no chance to close anything
    run.wait()
    frames, step, p = frames_of(partial)
    assert frames >= 2
    assert list(step) == list(range(0, 5 * frames, 5))
    assert np.isfinite(p).all() and (np.abs(p).sum(axis=(1, 2)) > 0).all()  # every frame whole
    t = flock2.read_trajectory(partial)
    assert t["position"].shape[0] == frames


def test_an_interrupted_run_closes_its_file(tmp_path):
    out = tmp_path / "stopped"
    run = subprocess.Popen(
        [CLI, "run", str(QUICK), "--quiet", "--threads", "1", "--out", str(out), "--set",
         "flock.0.count=300", "simulation.duration=600", "output.trajectory_every=5",
         'output.trajectory_format="h5md"'], cwd=SOURCE, stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not (out / "trajectory.h5.partial").exists():
        time.sleep(0.2)
    time.sleep(1.0)
    run.send_signal(signal.SIGINT)
    assert run.wait() == 130
    frames, _, _ = frames_of(out / "trajectory.h5")
    assert frames >= 1
    assert not (out / "trajectory.h5.partial").exists()


def test_a_python_process_that_dies_mid_run_leaves_a_readable_file(tmp_path):
    out = tmp_path / "died"
    code = f"""
import os, flock2
scene = flock2.load_scene({str(QUICK)!r}, set={SMALL + ['output.trajectory_every=10', 'output.trajectory_format="h5md"']!r})
sim = flock2.Simulation(scene, threads=1, out={str(out)!r})
sim.step(55)
os._exit(0)   # dies without closing: frames 0, 10, ..., 50 were flushed
"""
    subprocess.run([sys.executable, "-c", code], check=True, cwd=SOURCE,
                   env={**os.environ})
    frames, step, _ = frames_of(out / "trajectory.h5.partial")
    assert frames == 6 and list(step) == [0, 10, 20, 30, 40, 50]


def test_analyze_refuses_an_h5md_file_whose_times_do_not_increase(runs, tmp_path):
    bad = tmp_path / "bad"
    shutil.copytree(runs[1], bad)
    with h5py.File(bad / "trajectory.h5", "r+") as f:
        t = f["particles/birds/position/time"]
        t[2] = t[1]
        repeated = t[1]
    done = cli("analyze", bad, "--quiet", check=False)
    assert done.returncode == 2, done.stdout + done.stderr
    assert (f"trajectory.h5: frame 2 (from 0) at t = {repeated:.10g} s does not follow the one "
            f"before it (t = {repeated:.10g} s)") in done.stderr
