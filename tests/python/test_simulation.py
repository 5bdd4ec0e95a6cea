"""Simulation: its arrays equal the command line's final_state.csv bit for bit, views are
read-only, the metrics are series.csv's row, and step() releases the GIL."""

import threading

import numpy as np
import pytest

import flock2
from conftest import QUICK, SMALL, cli, csv_text


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    """A short command-line run of the quick scene on one thread."""
    out = tmp_path_factory.mktemp("cli") / "run"
    cli("run", QUICK, "--quiet", "--threads", "1", "--out", out, "--set", *SMALL)
    return out


def final_state_lines(sim):
    """final_state.csv as the run would write it from the simulation's arrays."""
    p, v, q, w = sim.positions, sim.velocities, sim.orientations, sim.angular_velocities
    n, b = sim.visible_counts, sim.boundary_flags
    lines = []
    for i in range(sim.bird_count):
        values = [i, *p[i], *v[i], *q[i], *w[i], n[i], int(b[i])]
        lines.append(",".join(csv_text(x) for x in values))
    return lines


def test_the_arrays_after_a_run_equal_the_command_lines_final_state_bit_for_bit(cli_run):
    scene = flock2.load_scene(QUICK, set=SMALL)
    with flock2.Simulation(scene, threads=2) as sim:  # another thread count, nothing recorded
        sim.step(sim.planned_steps)
        assert sim.steps == 200 and sim.time == pytest.approx(1.0)
        got = final_state_lines(sim)
    want = (cli_run / "final_state.csv").read_text().splitlines()[1:]
    assert len(got) == 200
    assert got == want


def test_the_same_run_in_pieces_on_another_thread_count_gives_the_same_doubles():
    scene = flock2.load_scene(QUICK, set=SMALL)
    a = flock2.Simulation(scene, threads=1)
    b = flock2.Simulation(scene, threads=2)
    a.step(120)
    for _ in range(12):
        b.step(10)
    for name in ("positions", "velocities", "orientations", "angular_velocities"):
        x, y = getattr(a, name), getattr(b, name)
        assert x.tobytes() == y.tobytes(), name  # bit-identical


def test_the_metrics_are_the_row_series_csv_holds(cli_run):
    scene = flock2.load_scene(QUICK, set=SMALL)
    sim = flock2.Simulation(scene, threads=1)
    sim.step(sim.planned_steps)
    metrics = sim.metrics()
    header, *rows = (cli_run / "series.csv").read_text().splitlines()
    assert list(metrics) == header.split(",")
    assert [csv_text(x) for x in metrics.values()] == rows[-1].split(",")
    observables = sim.observables()
    assert list(observables) == flock2.observable_columns()
    assert observables["time_s"] == pytest.approx(1.0)
    assert 0 <= observables["polarization"] <= 1


def test_views_are_read_only_and_copies_are_yours():
    sim = flock2.Simulation(flock2.load_scene(QUICK, set=SMALL), threads=1)
    sim.step(2)
    for name in ("positions", "velocities", "angular_velocities", "visible_counts",
                 "boundary_flags"):
        a = getattr(sim, name)
        assert not a.flags.writeable, name
        with pytest.raises(ValueError):
            a[0] = 0
    for name, shape in (("orientations", (200, 4)), ("lift", (200, 3)), ("drag", (200, 3)),
                        ("thrust", (200, 3)), ("turn_demand", (200, 2)),
                        ("angular_accelerations", (200, 3))):
        a = getattr(sim, name)
        assert a.shape == shape, name
        assert a.flags.writeable, name
        assert a.dtype == np.float64
    assert sim.positions.shape == (200, 3) and sim.positions.dtype == np.float64
    assert sim.visible_counts.dtype == np.int32
    assert sim.boundary_flags.dtype == np.bool_
    # Unit quaternions, w first; thrust is forward.
    q = sim.orientations
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0)
    assert (np.einsum("ij,ij->i", sim.thrust, sim.velocities) > 0).all()
    # A view shows the buffer: taken again after a step it holds the new state.
    before = sim.positions.copy()
    sim.step(1)
    assert not np.array_equal(before, sim.positions)
    # Past the spawn's pull-up (lift 1.2-1.23 times the weight over the first 20 steps), at 1 s
    # the lift holds about the weight (0.94-0.95 of it, measured).
    sim.step(197)
    assert np.allclose(sim.lift[:, 1].mean(), 0.08 * 9.8, rtol=0.1)


def test_a_recording_run_stops_at_its_duration_and_bad_arguments_are_errors(tmp_path):
    sim = flock2.Simulation(flock2.load_scene(QUICK, set=SMALL), threads=1, out=tmp_path / "r")
    assert sim.recording and sim.planned_steps == 200
    with pytest.raises(ValueError, match="simulation.duration"):
        sim.step(201)
    with pytest.raises(ValueError):
        sim.step(-1)
    sim.step(200)
    result = sim.close()
    assert result["steps"] == 200 and not result["interrupted"]
    with pytest.raises(RuntimeError):
        sim.step(1)
    assert (tmp_path / "r" / "summary.csv").exists()
    with pytest.raises(ValueError, match="threads"):
        flock2.Simulation(flock2.load_scene(QUICK, set=SMALL), threads=0)


def test_a_python_thread_makes_progress_while_step_runs():
    sim = flock2.Simulation(flock2.load_scene(QUICK, set=SMALL), threads=1)
    sim.step(1)
    done = threading.Event()
    counts = []

    def count():
        n = 0
        while not done.is_set():
            n += 1
        counts.append(n)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        start = sim.steps
        sim.step(1000)  # about a second of work with the GIL released
        assert sim.steps == start + 1000
    finally:
        done.set()
        counter.join()
    # Holding the GIL for the whole step would leave the counter at (almost) nothing.
    assert counts[0] > 100_000


def test_another_thread_cannot_use_a_stepping_simulation():
    sim = flock2.Simulation(flock2.load_scene(QUICK, set=SMALL), threads=1)
    errors = []
    stepping = threading.Thread(target=lambda: sim.step(600))
    stepping.start()
    while stepping.is_alive():
        try:
            sim.positions
        except RuntimeError as e:
            errors.append(str(e))
            break
    stepping.join()
    assert errors and "another thread" in errors[0]
