"""The analysis functions on NumPy arrays give the numbers the run's own files hold."""

import numpy as np
import pytest

import flock2
from conftest import QUICK, SMALL, cli, csv_text


def read_csv(path):
    header, *rows = path.read_text().splitlines()
    return header.split(","), [row.split(",") for row in rows]


def test_field_observables_of_the_arrays_are_the_runs_observables_row(tmp_path):
    sets = SMALL + ["output.observables=true", "output.observables_interval=1"]
    cli("run", QUICK, "--quiet", "--threads", "1", "--out", tmp_path, "--set", *sets)
    scene = flock2.load_scene(QUICK, set=sets)
    sim = flock2.Simulation(scene, threads=1)
    sim.step(sim.planned_steps)
    got = flock2.field_observables(sim.positions, sim.velocities, scene=scene, time=sim.time)
    header, rows = read_csv(tmp_path / "observables.csv")
    assert header == flock2.observable_columns()
    assert [csv_text(got[c]) for c in header] == rows[-1]
    assert got["correlations"] and got["correlations"][0]["cluster"] == 0
    assert [csv_text(v) for v in sim.observables().values()] == rows[-1]


def test_flock_metrics_of_aligned_birds():
    x = np.arange(50, dtype=float)
    positions = np.stack([x, np.full(50, 40.0), np.zeros(50)], axis=1)  # a line, 1 m apart
    velocities = np.tile([10.0, 0.0, 0.0], (50, 1))
    m = flock2.flock_metrics(positions, velocities)
    assert m["polarization"] == pytest.approx(1.0)
    assert m["mean_speed_mps"] == pytest.approx(10.0)
    assert m["mean_nn_distance_m"] == pytest.approx(1.0)
    assert m["largest_cluster_fraction"] == pytest.approx(1.0)
    with pytest.raises(ValueError):
        flock2.flock_metrics(positions[:, :2], velocities)


def test_the_spectrum_of_the_arrays_is_the_runs_spectrum(tmp_path):
    sets = SMALL + ["output.spectrum=true", "output.spectrum_window=32",
                    "output.spectrum_hop=4"]
    cli("run", QUICK, "--quiet", "--threads", "1", "--out", tmp_path, "--set", *sets)
    scene = flock2.load_scene(QUICK, set=sets)
    sim = flock2.Simulation(scene, threads=1)
    alpha = []
    for _ in range(sim.planned_steps):
        sim.step()
        alpha.append(np.linalg.norm(sim.angular_accelerations, axis=1))
    s = flock2.spectrum(np.array(alpha), scene.dt, window=32, hop=4)
    _, rows = read_csv(tmp_path / "spectrum.csv")
    assert len(rows) == len(s["time"]) > 10
    for k, row in enumerate(rows):
        assert [csv_text(s[c][k]) for c in ("time", "se", "low", "high")] == row
    assert s["power"].shape == (len(rows), 17)
    assert s["frequency"][1] == pytest.approx(200 / 32)
    events = flock2.spectral_events(s["time"], s["se"], start_time=scene.settle_time,
                                    threshold=0.01)
    _, event_rows = read_csv(tmp_path / "events.csv")
    assert len(events["time"]) == len(event_rows)
    for k, row in enumerate(event_rows):
        assert csv_text(events["time"][k]) == row[0]
        assert csv_text(100 * events["deviation"][k]) == row[2]
