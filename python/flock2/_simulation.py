"""Simulation: a scene flown step by step, its state as NumPy arrays."""

import os

from . import _flock2
from ._scene import Scene, load_scene

NonFiniteError = _flock2.NonFiniteError
NonFiniteError.__module__ = "flock2"
NonFiniteError.__doc__ = """A run stopped because a bird's state, force or torque turned non-finite.

The text names the bird, the step, the time and the quantity, as ``flock2 run`` prints it; the
outputs written up to that step end at their last whole row."""


class Simulation:
    """A scene flown step by step: the same world, model and outputs as ``flock2 run``.

    ``scene`` is a :class:`Scene` or a scene file path. ``threads``: OpenMP threads of the
    step (None: every core); results do not depend on it. ``out``: a folder to record the run
    in, or None to record nothing. Recording writes exactly the files ``flock2 run`` writes
    (scene.toml at once; series.csv, the trajectory, observables ... as the steps are flown;
    final_state.csv and summary.csv when closed), byte for byte the same for the same scene and
    seed (summary.csv's wall_s aside); it does not clear the folder or draw figures first
    (:func:`flock2.run` does). A recording run flies at most ``planned_steps`` steps; one that
    records nothing flies as long as it is stepped.

    The state arrays say whether they are **views** or **copies**. A view is read-only and
    shows the simulation's own buffer: it is valid until the next :meth:`step`, after which its
    contents are undefined (take the property again, or keep ``array.copy()``). Copies are
    yours. Arrays are indexed by bird (the order of the [[flock]] entries, then spawn order).

    Use it as a context manager, or call :meth:`close`, to finish the outputs. A simulation
    is used from one thread at a time: :meth:`step` releases the GIL while it flies, and any
    other call on the same simulation meanwhile raises RuntimeError.
    """

    def __init__(self, scene, threads=None, out=None):
        if not isinstance(scene, Scene):
            scene = load_scene(scene)
        self._scene = scene
        self._native = _flock2.Simulation(scene._native, threads,
                                          None if out is None else os.fspath(out))

    # --- stepping -------------------------------------------------------------------------
    def step(self, n=1):
        """Flies ``n`` steps of ``dt`` (one Bullet substep each) and records them.

        Releases the GIL while flying, so other Python threads run; Ctrl-C raises
        KeyboardInterrupt between two steps (the simulation stays usable). Raises ValueError
        for a negative ``n`` or, when recording, for steps past the scene's duration (raise
        simulation.duration to fly longer), NonFiniteError if a value turns non-finite, and
        RuntimeError after :meth:`close`.
        """
        self._native.step(int(n))

    def close(self):
        """Finishes the run: final_state.csv and (if every planned step was flown) summary.csv
        are written and every file is closed. Returns :attr:`result`. Idempotent; the state
        can still be read afterwards, but not stepped."""
        return self._native.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    # --- about the run ----------------------------------------------------------------------
    @property
    def scene(self):
        """The :class:`Scene` being flown."""
        return self._scene

    @property
    def time(self):
        """Simulated time flown [s] (steps * dt)."""
        return self._native.time

    @property
    def steps(self):
        """Steps flown so far."""
        return self._native.steps

    @property
    def planned_steps(self):
        """The scene's duration in steps, round(duration / dt)."""
        return self._native.planned_steps

    @property
    def dt(self):
        """The step [s]."""
        return self._scene.dt

    @property
    def bird_count(self):
        """Birds in the flock (N)."""
        return self._native.bird_count

    @property
    def threads(self):
        """OpenMP threads of the step."""
        return self._native.threads

    @property
    def out(self):
        """The folder the run is recorded in, or None."""
        return self._native.out

    @property
    def recording(self):
        """Whether the run writes its outputs (``out`` was given)."""
        return self._native.recording

    @property
    def finished(self):
        """Whether :meth:`close` has been called."""
        return self._native.finished

    @property
    def result(self):
        """What the run measured so far, as a dict: steps, interrupted, wall_s, step_s,
        spectral_events, event_energy, low_band_energy, high_band_energy [(rad/s^2)^2],
        obstacle_collisions, ground_collisions, catches, strikes, frames and energy (flock means
        of P_lift_W, P_drag_W, P_accel_W, P_turn_W, P_mech_W [W], speed_mps, induced_turn_W over
        (settle_time, duration], with output.energy). Complete after :meth:`close`."""
        return self._native.result

    # --- the state ------------------------------------------------------------------------
    @property
    def positions(self):
        """Centre-of-mass positions, world frame [m], shape (N, 3), float64 (x, y, z; y up).
        A read-only **view**, valid until the next step."""
        return self._native.positions

    @property
    def velocities(self):
        """Linear velocities, world frame [m/s], shape (N, 3). A read-only **view**, valid until
        the next step."""
        return self._native.velocities

    @property
    def orientations(self):
        """Unit quaternions body -> world, shape (N, 4), scalar first (w, x, y, z), Hamilton
        convention: a bird's forward axis is q (1, 0, 0) q*, its up axis q (0, 1, 0) q*, its
        right wing q (0, 0, 1) q*. A **copy** (Bullet stores x, y, z, w)."""
        return self._native.orientations

    @property
    def angular_velocities(self):
        """Angular velocities, world frame [rad/s], shape (N, 3). A read-only **view**, valid
        until the next step."""
        return self._native.angular_velocities

    @property
    def visible_counts(self):
        """n_i: the birds each bird saw within the visual radius R in the last substep, counted
        up to max(B, k) (the boundary term needs no more), shape (N,), int32. A read-only
        **view**, valid until the next step; zeros (a copy) before the first step."""
        return self._native.visible_counts

    @property
    def boundary_flags(self):
        """Whether the boundary term acted on each bird in the last substep, shape (N,), bool.
        A read-only **view**, valid until the next step; all False (a copy) before the first
        step and for the Reynolds model."""
        return self._native.boundary_flags

    @property
    def lift(self):
        """The last substep's lift on each bird, world frame [N], shape (N, 3). A **copy**;
        zeros before the first step and for the Reynolds model (no aerodynamics)."""
        return self._native.lift

    @property
    def drag(self):
        """The last substep's drag on each bird, world frame [N], shape (N, 3). A **copy**."""
        return self._native.drag

    @property
    def thrust(self):
        """The last substep's thrust on each bird, world frame [N], shape (N, 3), along the
        airflow. A **copy**."""
        return self._native.thrust

    @property
    def turn_demand(self):
        """The turn demand each bird flew in the last substep [rad], shape (N, 2): yaw (about
        the body's -up axis, positive to the right) and pitch (about the right wing, positive
        up). A **copy**."""
        return self._native.turn_demand

    @property
    def angular_accelerations(self):
        """(omega - omega_prev) / dt of each body over the last substep, world frame
        [rad/s^2], shape (N, 3): the signal of the frequency analysis (its norm). A **copy**."""
        return self._native.angular_accelerations

    # --- measurements -----------------------------------------------------------------------
    def metrics(self):
        """The series.csv row of the state now, as a dict of column -> value: time_s,
        mean_speed_mps, polarization, largest_cluster_fraction, subflocks,
        mean_nn_distance_m, close_fraction, isolated_fraction, extent1_m..extent3_m,
        extent_ratio_21, extent_ratio_31, boundary_fraction, mean/min/max_height_m, then the
        scene's collision, obstacle and predator columns (README, "Outputs of flock2 run").
        Measured on demand; it changes nothing the run records."""
        return self._native.metrics()

    def observables(self):
        """The field observables of the flock now (the observables.csv row: spacing r1..r10
        with the border correction, density, shape I1..I3 and angles, polarization, milling,
        correlation lengths ...; README, "Field observables"), as a dict, measured with the scene's
        output.cluster_distance and output.min_subflock. Costs about 0.1 s at 5,000 birds."""
        return self._native.observables()

    def __repr__(self):
        return (f"<flock2.Simulation {self._scene.source or 'text'}: {self.bird_count} birds, "
                f"t = {self.time:g} s, {'recording to ' + str(self.out) if self.recording else 'recording nothing'}>")
