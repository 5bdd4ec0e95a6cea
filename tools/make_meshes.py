#!/usr/bin/env python3
"""Generate flock2's own low-poly meshes as Wavefront OBJ files in meshes/.

Usage:
    python3 tools/make_meshes.py          # (re)write meshes/*.obj and meshes/README.md
    python3 tools/make_meshes.py --check  # write nothing; fail if a file on disk differs

Standard library only. The output is deterministic: running the script again rewrites the
same bytes (files whose content is unchanged are not touched at all).

Conventions for every mesh: metres, right-handed, +y up. Birds face +x with +z to the bird's
right and have their origin at the centre of mass. Triangles wind counter-clockwise seen from
outside (normal = (b - a) x (c - a) points out). Vertex coordinates are rounded to 4 decimals
before any check, so the checks see exactly what the files contain.

Self-checks (any failure: message on stderr and exit status 1):
  * every face has 3 distinct, valid indices, and every vertex is used;
  * no degenerate triangle (area > 1e-9 m^2);
  * every directed edge occurs once; in a closed mesh each edge is shared by exactly two
    triangles with opposite orientation (watertight, consistently wound);
  * every closed shell (connected component) has positive signed volume (winds outward);
  * open surfaces marked as facing up have every normal with y > 0;
  * triangle budgets of the bird meshes.
"""

import math
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT_DIR = os.path.join(REPO, "meshes")
AREA_EPS = 1e-9


# --------------------------------------------------------------------------- geometry helpers

def rnd(value):
    """Rounds a coordinate to 4 decimals (and turns -0.0 into 0.0)."""
    return round(value, 4) + 0.0


def fmt(value):
    text = "%.4f" % value
    text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def tri_normal(p, q, r):
    return cross(sub(q, p), sub(r, p))


class Shell:
    """One connected piece of a mesh: its own vertices and triangles (local indices)."""

    def __init__(self, name):
        self.name = name
        self.verts = []
        self.faces = []

    def vert(self, p):
        self.verts.append((rnd(p[0]), rnd(p[1]), rnd(p[2])))
        return len(self.verts) - 1

    def tri(self, a, b, c):
        self.faces.append((a, b, c))

    def signed_volume(self):
        total = 0.0
        for a, b, c in self.faces:
            total += dot(self.verts[a], cross(self.verts[b], self.verts[c]))
        return total / 6.0

    def orient_outward(self):
        """Flips the winding of a closed shell whose triangles wind inward."""
        if self.signed_volume() < 0.0:
            self.faces = [(a, c, b) for a, b, c in self.faces]
        return self

    def mirrored_z(self, name):
        """Mirror image in the z = 0 plane, winding reversed so it stays outward."""
        other = Shell(name)
        other.verts = [(x, y, rnd(-z)) for x, y, z in self.verts]
        other.faces = [(a, c, b) for a, b, c in self.faces]
        return other


def loft(shell, sections):
    """Skins a sequence of sections into a closed shell.

    Each section is a ring (list of k >= 3 points, all rings the same k, same rotational order)
    or a single apex point (allowed only first or last). An end that is a ring is closed with a
    fan, so end rings must be convex. Call orient_outward() afterwards.
    """
    ids = []
    for sec in sections:
        if isinstance(sec[0], (int, float)):
            ids.append(shell.vert(sec))
        else:
            ids.append([shell.vert(p) for p in sec])
    rings = [s for s in ids if isinstance(s, list)]
    k = len(rings[0])
    assert all(len(r) == k for r in rings), "rings of different sizes"
    for i in range(len(ids) - 1):
        a, b = ids[i], ids[i + 1]
        for j in range(k):
            jn = (j + 1) % k
            if isinstance(a, int):
                shell.tri(a, b[j], b[jn])
            elif isinstance(b, int):
                shell.tri(a[j], b, a[jn])
            else:
                shell.tri(a[j], b[j], b[jn])
                shell.tri(a[j], b[jn], a[jn])
    first, last = ids[0], ids[-1]
    for end in (first, last):
        if isinstance(end, list):
            assert_convex(shell, end)
    if isinstance(first, list):
        for j in range(1, k - 1):
            shell.tri(first[0], first[j], first[j + 1])
    if isinstance(last, list):
        for j in range(1, k - 1):
            shell.tri(last[0], last[j + 1], last[j])
    return shell


def assert_convex(shell, ring):
    """A ring closed with a fan must be a planar convex polygon, or the fan would fold over."""
    pts = [shell.verts[i] for i in ring]
    k = len(pts)
    ref = None
    for j in range(k):
        n = tri_normal(pts[j - 1], pts[j], pts[(j + 1) % k])
        if ref is None:
            ref = n
        assert norm(n) > 0.0 and dot(n, ref) > 0.0, "end ring is not convex"
        off = abs(dot(sub(pts[j], pts[0]), ref)) / norm(ref)
        assert off < 1e-6, "end ring is not planar"


def ellipse_ring(x, yc, ry, rz, k):
    """Cross-section of a body around the x axis: k points, first one at the top."""
    ring = []
    for j in range(k):
        t = 2.0 * math.pi * j / k
        ring.append((x, yc + ry * math.cos(t), rz * math.sin(t)))
    return ring


def body_shell(name, nose, stations, tail, k):
    """Tapered body: apex `nose` (x, y), rings (x, yc, ry, rz), apex `tail` (x, y)."""
    sections = [(nose[0], nose[1], 0.0)]
    sections += [ellipse_ring(x, yc, ry, rz, k) for x, yc, ry, rz in stations]
    sections.append((tail[0], tail[1], 0.0))
    return loft(Shell(name), sections).orient_outward()


def wing_shell(name, stations, tip):
    """Thin closed wing on the +z side, lofted from diamond-shaped chord sections.

    stations: (z, x_leading, x_trailing, thickness, y) from root to tip; tip: (x, y, z).
    The thickest point of each section is at 30 % chord.
    """
    sections = []
    for z, x_le, x_te, thick, y in stations:
        x_mid = x_le - 0.3 * (x_le - x_te)
        sections.append([
            (x_le, y, z),
            (x_mid, y + 0.5 * thick, z),
            (x_te, y, z),
            (x_mid, y - 0.5 * thick, z),
        ])
    sections.append(tip)
    return loft(Shell(name), sections).orient_outward()


def slab_shell(name, outline_xz, y, thick):
    """Thin flat plate: convex outline (x, z) extruded +-thick/2 around height y."""
    lower = [(x, y - 0.5 * thick, z) for x, z in outline_xz]
    upper = [(x, y + 0.5 * thick, z) for x, z in outline_xz]
    return loft(Shell(name), [lower, upper]).orient_outward()


def icosphere(subdivisions):
    """Unit icosphere: (vertices, outward CCW faces)."""
    phi = (1.0 + math.sqrt(5.0)) / 2.0
    pts = []
    for s1 in (-1.0, 1.0):
        for s2 in (-phi, phi):
            pts += [(0.0, s1, s2), (s1, s2, 0.0), (s2, 0.0, s1)]
    # Faces of the icosahedron: the triples of vertices that are pairwise one edge (2.0) apart.
    faces = []
    n = len(pts)
    near = lambda i, j: abs(norm(sub(pts[i], pts[j])) - 2.0) < 1e-9
    for a in range(n):
        for b in range(a + 1, n):
            if not near(a, b):
                continue
            for c in range(b + 1, n):
                if near(a, c) and near(b, c):
                    if dot(tri_normal(pts[a], pts[b], pts[c]), pts[a]) > 0.0:
                        faces.append((a, b, c))
                    else:
                        faces.append((a, c, b))
    assert len(faces) == 20
    verts = [tuple(c / norm(p) for c in p) for p in pts]
    for _ in range(subdivisions):
        cache = {}

        def mid(i, j):
            key = (min(i, j), max(i, j))
            if key not in cache:
                m = tuple(0.5 * (verts[i][t] + verts[j][t]) for t in range(3))
                length = norm(m)
                verts.append(tuple(c / length for c in m))
                cache[key] = len(verts) - 1
            return cache[key]

        refined = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = refined
    return verts, faces


# --------------------------------------------------------------------------- the meshes

class MeshSpec:
    def __init__(self, name, title, shells, closed, origin, axes, use, size_note,
                 max_triangles=None, faces_up=False):
        self.name = name
        self.title = title
        self.shells = shells
        self.closed = closed
        self.origin = origin
        self.axes = axes
        self.use = use
        self.size_note = size_note
        self.max_triangles = max_triangles
        self.faces_up = faces_up

    def joined(self):
        verts, faces = [], []
        for shell in self.shells:
            base = len(verts)
            verts += shell.verts
            faces += [(a + base, b + base, c + base) for a, b, c in shell.faces]
        return verts, faces


BIRD_AXES = "+x forward (beak), +y up, +z to the bird's right"


def make_starling():
    # Body: beak tip at x = +0.092, rump ends inside the tail plate; 8-sided sections.
    body = body_shell(
        "body",
        nose=(0.092, 0.006),
        stations=[
            # x,     yc,    ry,    rz
            (0.078, 0.007, 0.004, 0.004),   # base of the beak
            (0.064, 0.010, 0.014, 0.013),   # head
            (0.046, 0.007, 0.015, 0.014),   # neck
            (0.022, 0.001, 0.022, 0.020),   # chest
            (-0.012, 0.000, 0.021, 0.019),  # belly
            (-0.042, 0.003, 0.013, 0.012),  # rump
            (-0.060, 0.005, 0.006, 0.006),
        ],
        tail=(-0.072, 0.006),
        k=8,
    )
    # Short, square-ended tail that widens backwards: a thin plate under the rump.
    tail = slab_shell(
        "tail",
        [(-0.044, -0.007), (-0.044, 0.007), (-0.096, 0.022), (-0.108, 0.012),
         (-0.108, -0.012), (-0.096, -0.022)],
        y=0.004, thick=0.003)
    # Starlings have short, pointed, triangular wings.
    right = wing_shell(
        "wing_right",
        [
            # z,     x_le,   x_te,   thick, y
            (0.010, 0.034, -0.026, 0.008, 0.008),
            (0.060, 0.031, -0.030, 0.006, 0.011),
            (0.120, 0.012, -0.040, 0.004, 0.014),
        ],
        tip=(-0.044, 0.016, 0.190),
    )
    left = right.mirrored_z("wing_left")
    return MeshSpec(
        "starling", "European starling (Sturnus vulgaris), low poly",
        [body, tail, right, left], closed=True,
        origin="centre of mass (mid-body, at the wing roots)",
        axes=BIRD_AXES,
        use="instanced rendering of the flock's birds",
        size_note="about 0.20 m long (x), 0.38 m wingspan (z)",
        max_triangles=200)


def make_falcon():
    body = body_shell(
        "body",
        nose=(0.175, -0.004),            # hooked beak, tip slightly low
        stations=[
            # x,     yc,     ry,    rz
            (0.160, 0.004, 0.010, 0.010),   # base of the beak
            (0.136, 0.012, 0.030, 0.029),   # head
            (0.100, 0.006, 0.033, 0.032),   # neck
            (0.050, 0.000, 0.050, 0.047),   # chest
            (-0.012, 0.000, 0.047, 0.044),  # belly
            (-0.072, 0.005, 0.033, 0.031),
            (-0.122, 0.009, 0.017, 0.018),  # rump
        ],
        tail=(-0.152, 0.011),
        k=10,
    )
    # Long, narrow tail with a slightly rounded end.
    tail = slab_shell(
        "tail",
        [(-0.110, -0.020), (-0.110, 0.020), (-0.230, 0.040), (-0.262, 0.034),
         (-0.275, 0.012), (-0.275, -0.012), (-0.262, -0.034), (-0.230, -0.040)],
        y=0.010, thick=0.006)
    # Long, pointed wings swept back from the wrist.
    right = wing_shell(
        "wing_right",
        [
            # z,     x_le,    x_te,   thick, y
            (0.020, 0.075, -0.058, 0.022, 0.008),
            (0.120, 0.082, -0.070, 0.016, 0.015),
            (0.220, 0.064, -0.076, 0.012, 0.021),   # wrist
            (0.320, 0.012, -0.088, 0.008, 0.023),
            (0.420, -0.058, -0.118, 0.005, 0.022),
        ],
        tip=(-0.132, 0.020, 0.500),
    )
    left = right.mirrored_z("wing_left")
    return MeshSpec(
        "falcon", "Peregrine falcon (Falco peregrinus), low poly",
        [body, tail, right, left], closed=True,
        origin="centre of mass (mid-body, at the wing roots)",
        axes=BIRD_AXES,
        use="rendering of the predator",
        size_note="about 0.45 m long (x), 1.0 m wingspan (z)",
        max_triangles=300)


def square(half, y):
    # Counter-clockwise seen from above; the loft orientation is fixed by orient_outward().
    return [(half, y, half), (half, y, -half), (-half, y, -half), (-half, y, half)]


def make_tower():
    shell = loft(Shell("tower"), [
        square(3.0, 0.0),     # 6 m x 6 m footprint
        square(2.6, 35.0),    # slightly tapered shaft
        square(3.0, 35.0),    # overhanging gallery
        square(3.0, 37.0),
        square(2.4, 37.0),
        (0.0, 40.0, 0.0),     # pyramid roof
    ]).orient_outward()
    return MeshSpec(
        "tower", "Tower: tapered square shaft, gallery and pyramid roof",
        [shell], closed=True,
        origin="centre of the base (y = 0 at the bottom)",
        axes="+y up; sides face +-x and +-z",
        use="static obstacle (roosting / landmark) and drawing",
        size_note="6 m x 6 m footprint, 40 m tall")


def make_tree():
    k = 8
    trunk = loft(Shell("trunk"), [
        ellipse_ring_y(0.0, 0.30, k),
        ellipse_ring_y(5.0, 0.22, k),   # top hidden inside the crown
    ]).orient_outward()

    unit, faces = icosphere(1)
    crown = Shell("crown")
    for x, y, z in unit:
        # Gentle deterministic lumps; the shape stays star-shaped around its centre.
        lump = 1.0 + 0.06 * math.sin(2.7 * x + 1.3 * y) * math.cos(3.1 * z - 0.5 * y)
        crown.vert((3.0 * lump * x, 7.85 + 3.95 * lump * y, 3.0 * lump * z))
    for a, b, c in faces:
        crown.tri(a, b, c)
    crown.orient_outward()
    return MeshSpec(
        "tree", "Tree: trunk and lumpy crown (two closed shells)",
        [trunk, crown], closed=True,
        origin="centre of the base of the trunk (y = 0 at the ground)",
        axes="+y up",
        use="static obstacle (perching / cover) and drawing",
        size_note="about 12 m tall, crown about 6 m wide, trunk 0.6 m thick")


def ellipse_ring_y(y, r, k):
    """Horizontal circle of radius r at height y (k points)."""
    return [(r * math.cos(2.0 * math.pi * j / k), y, r * math.sin(2.0 * math.pi * j / k))
            for j in range(k)]


def terrain_raw(x, z):
    hills = [
        # cx,    cz,    height, sigma
        (-55.0, -40.0, 11.0, 28.0),
        (45.0, 50.0, 13.0, 32.0),
        (60.0, -60.0, 7.0, 22.0),
        (-50.0, 65.0, 6.0, 20.0),
        (5.0, 0.0, 2.5, 40.0),
    ]
    h = 0.0
    for cx, cz, height, sigma in hills:
        h += height * math.exp(-((x - cx) ** 2 + (z - cz) ** 2) / (2.0 * sigma * sigma))
    h += 1.2 * math.sin(x / 23.0 + 0.4) * math.cos(z / 31.0 - 0.7)
    h += 0.6 * math.sin((x + z) / 17.0)
    return h


def make_terrain():
    n = 40                # quads per side
    size = 200.0
    top = 15.0
    step = size / n
    coords = [-0.5 * size + i * step for i in range(n + 1)]
    raw = [[terrain_raw(x, z) for x in coords] for z in coords]
    lo = min(min(row) for row in raw)
    hi = max(max(row) for row in raw)
    shell = Shell("terrain")
    ids = {}
    for iz, z in enumerate(coords):
        for ix, x in enumerate(coords):
            ids[ix, iz] = shell.vert((x, top * (raw[iz][ix] - lo) / (hi - lo), z))
    for iz in range(n):
        for ix in range(n):
            a, b = ids[ix, iz], ids[ix + 1, iz]
            c, d = ids[ix + 1, iz + 1], ids[ix, iz + 1]
            # (x, z) -> (x, z + 1) -> (x + 1, z) winds counter-clockwise seen from +y.
            if (ix + iz) % 2 == 0:
                shell.tri(a, d, c)
                shell.tri(a, c, b)
            else:
                shell.tri(a, d, b)
                shell.tri(b, d, c)
    return MeshSpec(
        "terrain", "Terrain patch: smooth height field of hills (open top surface)",
        [shell], closed=False,
        origin="centre of the patch in x and z; y = 0 at the lowest point",
        axes="+y up; top surface faces +y",
        use="static ground collision mesh and drawing",
        size_note="200 m x 200 m (x, z), heights 0 to 15 m, 40 x 40 quads",
        faces_up=True)


# --------------------------------------------------------------------------- checks

def bounding_box(verts):
    lo = tuple(min(v[i] for v in verts) for i in range(3))
    hi = tuple(max(v[i] for v in verts) for i in range(3))
    return lo, hi


def check(spec):
    """Returns a list of problems (empty when the mesh is fine)."""
    verts, faces = spec.joined()
    problems = []
    used = [False] * len(verts)
    directed = {}
    for n, (a, b, c) in enumerate(faces):
        if not all(0 <= i < len(verts) for i in (a, b, c)) or len({a, b, c}) != 3:
            problems.append("face %d has bad indices %r" % (n, (a, b, c)))
            continue
        for i in (a, b, c):
            used[i] = True
        normal = tri_normal(verts[a], verts[b], verts[c])
        area = 0.5 * norm(normal)
        if not area > AREA_EPS:
            problems.append("face %d is degenerate (area %.3g m^2)" % (n, area))
        if spec.faces_up and not normal[1] > 0.0:
            problems.append("face %d does not face +y" % n)
        for e in ((a, b), (b, c), (c, a)):
            directed[e] = directed.get(e, 0) + 1
    if not all(used):
        problems.append("%d unused vertices" % used.count(False))
    for (a, b), count in sorted(directed.items()):
        if count != 1:
            problems.append("edge %d->%d used %d times in the same direction" % (a, b, count))
        elif spec.closed and directed.get((b, a), 0) != 1:
            problems.append("edge %d->%d has no opposite partner (hole or flipped face)" % (a, b))
    if spec.closed:
        # Connected components of the triangle graph; each must enclose positive volume.
        parent = list(range(len(verts)))

        def find(i):
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for a, b, c in faces:
            parent[find(b)] = find(a)
            parent[find(c)] = find(a)
        volume = {}
        for a, b, c in faces:
            root = find(a)
            volume[root] = volume.get(root, 0.0) + dot(verts[a], cross(verts[b], verts[c])) / 6.0
        for root, vol in sorted(volume.items()):
            if not vol > 0.0:
                problems.append("shell containing vertex %d winds inward (volume %.3g)"
                                % (root, vol))
    if spec.max_triangles is not None and len(faces) >= spec.max_triangles:
        problems.append("%d triangles, budget is under %d" % (len(faces), spec.max_triangles))
    return problems


# --------------------------------------------------------------------------- output

def obj_text(spec):
    verts, faces = spec.joined()
    lo, hi = bounding_box(verts)
    dims = tuple(hi[i] - lo[i] for i in range(3))
    lines = [
        "# %s.obj - %s" % (spec.name, spec.title),
        "# Size: %s" % spec.size_note,
        "# Bounding box [m]: x %s..%s, y %s..%s, z %s..%s (%s x %s x %s)" % (
            fmt(lo[0]), fmt(hi[0]), fmt(lo[1]), fmt(hi[1]), fmt(lo[2]), fmt(hi[2]),
            fmt(dims[0]), fmt(dims[1]), fmt(dims[2])),
        "# Origin: %s" % spec.origin,
        "# Axes: metres, right-handed, %s" % spec.axes,
        "# %d vertices, %d triangles, %s; counter-clockwise winding seen from outside" % (
            len(verts), len(faces),
            "closed (watertight) shells: " + ", ".join(s.name for s in spec.shells)
            if spec.closed else "open surface"),
        "# Generated by tools/make_meshes.py (do not edit by hand); authored by the flock2 "
        "project",
        "o %s" % spec.name,
    ]
    base = 0
    for shell in spec.shells:
        if len(spec.shells) > 1:
            lines.append("g %s" % shell.name)
        for x, y, z in shell.verts:
            lines.append("v %s %s %s" % (fmt(x), fmt(y), fmt(z)))
        for a, b, c in shell.faces:
            lines.append("f %d %d %d" % (a + base + 1, b + base + 1, c + base + 1))
        base += len(shell.verts)
    return "\n".join(lines) + "\n"


def readme_text(specs):
    rows = []
    for spec in specs:
        verts, faces = spec.joined()
        lo, hi = bounding_box(verts)
        rows.append("| `%s.obj` | %d | %d | (%s, %s, %s) | (%s, %s, %s) | %s | %s | %s | %s |" % (
            spec.name, len(faces), len(verts),
            fmt(lo[0]), fmt(lo[1]), fmt(lo[2]), fmt(hi[0]), fmt(hi[1]), fmt(hi[2]),
            "closed, %d shell%s" % (len(spec.shells), "" if len(spec.shells) == 1 else "s")
            if spec.closed else "open",
            spec.origin, spec.axes, spec.use))
    return "\n".join([
        "# Meshes",
        "",
        "Low-poly triangle meshes authored by this project, as Wavefront OBJ files. They are",
        "generated by `tools/make_meshes.py`; do not edit them by hand. This file is generated",
        "too.",
        "",
        "Units are metres, right-handed, +y up. Every file is triangles only (`v` and `f` lines,",
        "1-based indices, no normals or texture coordinates), wound counter-clockwise seen from",
        "outside, with no degenerate triangles. Closed meshes are watertight: every edge is",
        "shared by exactly two triangles with opposite orientation. Several closed shells in one",
        "file (bird body, tail and wings; tree trunk and crown) may overlap each other.",
        "",
        "| File | Triangles | Vertices | Min (x, y, z) [m] | Max (x, y, z) [m] | Surface "
        "| Origin | Axes | Used for |",
        "|---|---:|---:|---|---|---|---|---|---|",
    ] + rows + [
        "",
        "## Regenerating",
        "",
        "```sh",
        "python3 tools/make_meshes.py          # rewrite meshes/*.obj and this README",
        "python3 tools/make_meshes.py --check  # only check that the files are up to date",
        "```",
        "",
        "The script uses only the Python 3 standard library and is deterministic: running it",
        "again produces byte-identical files. It prints each mesh's bounding box and triangle",
        "count and checks every mesh (no degenerate triangle, area > 1e-9 m^2; closed meshes",
        "watertight with consistent outward winding; the terrain's triangles all facing +y);",
        "it exits non-zero when a check fails.",
        "",
        "## License",
        "",
        "These meshes are authored by the flock2 project (generated from the project's own",
        "script, no third-party models or code) and are distributed under the MIT licence of",
        "the rest of the project (`LICENSE` at the repository root).",
        "",
    ])


def main(argv):
    check_only = "--check" in argv[1:]
    unknown = [a for a in argv[1:] if a != "--check"]
    if unknown:
        print("usage: make_meshes.py [--check]", file=sys.stderr)
        return 2
    specs = [make_starling(), make_falcon(), make_tower(), make_tree(), make_terrain()]
    failed = False
    outputs = []
    for spec in specs:
        verts, faces = spec.joined()
        lo, hi = bounding_box(verts)
        problems = check(spec)
        status = "ok" if not problems else "FAILED"
        print("%-13s %5d triangles %5d vertices  min (%s, %s, %s)  max (%s, %s, %s)  %s" % (
            spec.name + ".obj", len(faces), len(verts),
            fmt(lo[0]), fmt(lo[1]), fmt(lo[2]), fmt(hi[0]), fmt(hi[1]), fmt(hi[2]), status))
        for p in problems[:20]:
            print("  %s.obj: %s" % (spec.name, p), file=sys.stderr)
        if len(problems) > 20:
            print("  %s.obj: ... %d more problems" % (spec.name, len(problems) - 20),
                  file=sys.stderr)
        failed = failed or bool(problems)
        outputs.append((spec.name + ".obj", obj_text(spec)))
    outputs.append(("README.md", readme_text(specs)))
    if failed:
        print("make_meshes.py: checks failed; no files written", file=sys.stderr)
        return 1
    stale = []
    for filename, text in outputs:
        path = os.path.join(OUT_DIR, filename)
        data = text.encode("utf-8")
        try:
            with open(path, "rb") as f:
                current = f.read()
        except FileNotFoundError:
            current = None
        if current == data:
            continue
        if check_only:
            stale.append(filename)
            continue
        os.makedirs(OUT_DIR, exist_ok=True)
        with open(path, "wb") as f:
            f.write(data)
        print("wrote meshes/%s" % filename)
    if stale:
        print("make_meshes.py: out of date: %s (run python3 tools/make_meshes.py)"
              % ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
