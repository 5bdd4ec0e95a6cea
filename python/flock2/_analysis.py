"""The analysis functions on NumPy arrays: field observables, flock metrics, the spectrum of
angular accelerations and its spectral events (README, "Field observables" and "Frequency
analysis")."""

import numpy as np

from . import _flock2

def _box(scene, box, positions):
    """(min, max, wrap) of the world: from ``box`` = (min, max, wrap), else the scene's, else
    the birds' bounding box (1 m wider) without wrap-around."""
    if box is not None:
        lo, hi, wrap = box
        return [float(v) for v in lo], [float(v) for v in hi], bool(wrap)
    if scene is not None:
        return scene["world.min"], scene["world.max"], bool(scene["world.wrap"])
    p = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    if len(p) == 0:
        return [0.0] * 3, [1.0] * 3, False
    return list(p.min(axis=0) - 1.0), list(p.max(axis=0) + 1.0), False


def _vectors(a):
    return np.ascontiguousarray(a, dtype=np.float64)


def field_observables(positions, velocities, scene=None, time=0.0, box=None,
                      link_distance=None, min_subflock=None, correlation_min_birds=100):
    """The field observables of one snapshot (the observables.csv row; README, "Field
    observables"): birds are linked within ``link_distance`` [m] into clusters (nearest
    periodic image), the largest is the flock, and its spacing (r1..r10 with the Hanisch
    border correction), density, shape (I1 <= I2 <= I3 and their angles to gravity), order and
    correlation lengths are measured.

    ``positions`` [m] and ``velocities`` [m/s]: arrays of shape (N, 3), world frame, y up.
    ``scene``: a :class:`Scene` for the box (world.min, world.max, world.wrap: wrap-around in
    x and z) and for output.cluster_distance and output.min_subflock; ``box``: (min, max,
    wrap) instead; neither: a world without wrap-around. ``time`` [s] fills the time_s column.
    ``correlation_min_birds``: clusters this large get C(r).

    Returns a dict of observable_columns() -> value, plus ``correlations``: a list with one
    dict per cluster of at least correlation_min_birds birds (the flock first): cluster,
    birds, r_m (bin centres [m]), velocity and speed (C(r)), xi_velocity_m, xi_speed_m,
    size_m (L). Releases the GIL while measuring.
    """
    lo, hi, wrap = _box(scene, box, positions)
    if link_distance is None:
        link_distance = scene["output.cluster_distance"] if scene is not None else 5.0
    if min_subflock is None:
        min_subflock = scene["output.min_subflock"] if scene is not None else 10
    return _flock2.field_observables(_vectors(positions), _vectors(velocities), lo, hi, wrap,
                                     float(time), float(link_distance), int(min_subflock),
                                     int(correlation_min_birds))


def flock_metrics(positions, velocities, scene=None, box=None, cluster_distance=None,
                  min_subflock=None, close_distance=None, search_radius=None):
    """The series.csv metrics of one snapshot (without boundary_fraction, which needs the
    perception): mean speed [m/s], polarization |sum v/|v|| / N, the largest cluster's share
    and extents [m] (birds linked within ``cluster_distance``), sub-flocks (clusters of at least
    ``min_subflock``), the mean nearest-neighbour distance within ``search_radius`` [m], the
    fractions of close (nearest under ``close_distance`` [m]) and isolated birds, heights [m].

    Arrays of shape (N, 3) [m], [m/s]; ``scene`` or ``box`` as for :func:`field_observables`
    (the defaults then come from the scene's [output] and social.radius; without a scene 5 m,
    10 birds, 0.2 m, 10 m). Returns a dict.
    """
    lo, hi, wrap = _box(scene, box, positions)

    def pick(value, key, default):
        if value is not None:
            return value
        return scene[key] if scene is not None else default

    return _flock2.flock_metrics(_vectors(positions), _vectors(velocities), lo, hi, wrap,
                                 float(pick(cluster_distance, "output.cluster_distance", 5.0)),
                                 int(pick(min_subflock, "output.min_subflock", 10)),
                                 float(pick(close_distance, "output.close_distance", 0.2)),
                                 float(pick(search_radius, "social.radius", 10.0)))


def spectrum(alpha, dt, first_step=1, window=512, hop=8, se_limit=50.0, low_band=25.0,
             high_band=(75.0, 100.0), power=True):
    """The frequency analysis of paper section 3.2 (README, "Frequency analysis") of a flock's
    angular accelerations: every ``hop`` samples each bird's last ``window`` samples are
    Hann-windowed and Fourier transformed, |X(f)|^2 summed over birds.

    ``alpha``: |angular acceleration| [rad/s^2], shape (steps, N): row k sampled at step
    ``first_step + k`` (the run samples after every step from step 1, so
    ``np.linalg.norm(sim.angular_accelerations, axis=1)`` after each step gives the run's
    spectrum.csv). ``dt``: the step [s] (sample rate 1/dt). SE sums 0 < f < ``se_limit``
    [Hz]; the bands are 0 < f < ``low_band`` and ``high_band`` [Hz].

    Returns a dict: ``time`` (frame centres [s]), ``se``, ``low``, ``high`` (per frame,
    [(rad/s^2)^2]), ``frequency`` (bins [Hz]) and, with ``power``, ``power``: (frames, bins)
    F_total(f, t). Releases the GIL while transforming.
    """
    a = np.ascontiguousarray(alpha, dtype=np.float64)
    return _flock2.spectrum(a, float(dt), int(first_step), int(window), int(hop),
                            float(se_limit), float(low_band), float(high_band[0]),
                            float(high_band[1]), bool(power))


def spectral_events(time, se, start_time=0.0, threshold=0.01):
    """Spectral events from ``start_time`` [s] on (README, "Frequency analysis"): SE smoothed
    by a centred 5-frame mean, a least-squares trend line through it, and every local maximum
    more than ``threshold`` (0.01 = 1 %) above the line.

    ``time`` [s] and ``se`` [(rad/s^2)^2]: 1-D arrays (:func:`spectrum`'s). Returns a dict:
    ``time``, ``se`` and ``deviation`` (relative to the trend) of each event, the trend's
    ``slope`` [(rad/s^2)^2/s] and ``intercept``.
    """
    return _flock2.spectral_events(np.ascontiguousarray(time, dtype=np.float64),
                                   np.ascontiguousarray(se, dtype=np.float64),
                                   float(start_time), float(threshold))


def observable_columns():
    """The columns of observables.csv, in order (units in the names)."""
    return list(_flock2.observable_columns())


def series_columns():
    """The columns series.csv has for every scene, in order (units in the names)."""
    return list(_flock2.series_columns())
