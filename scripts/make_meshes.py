#!/usr/bin/env python3
"""Writes the preset meshes, public/meshes/NAME.obj (standard library only).

Every mesh is a list of triangles in metres, y up (the world's up at identity orientation),
written as OBJ `v` / `f` lines with 1-based indices. Thin shapes are single open surfaces
(each triangle is one face of a thin shell, seen from both sides); the sphere is a closed,
outward-wound solid. Thin meshes are translated so that their area centroid is at the
origin (the preset loader re-centres on the centre of mass anyway, point masses included).
Sizes are kept small (a few hundred to ~1400 triangles): the per-face model is evaluated
for 500 directions x all faces when a preset loads.

Usage: python3 scripts/make_meshes.py [OUTPUT_DIR]   (default: public/meshes)
"""

import json
import math
import os
import sys


# --- small mesh toolkit ---------------------------------------------------------------------

class Mesh:
    def __init__(self):
        self.v = []  # [x, y, z]
        self.f = []  # [a, b, c], 0-based
        self.landmarks = {}  # name -> [x, y, z]: points the preset files refer to

    def add(self, p):
        self.v.append([float(p[0]), float(p[1]), float(p[2])])
        return len(self.v) - 1

    def tri(self, a, b, c):
        self.f.append([a, b, c])

    def merge(self, other):
        base = len(self.v)
        self.v.extend([list(p) for p in other.v])
        self.f.extend([[a + base, b + base, c + base] for a, b, c in other.f])

    def translate(self, d):
        for p in list(self.v) + list(self.landmarks.values()):
            for k in range(3):
                p[k] += d[k]


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def area_and_centroid(mesh):
    total, c = 0.0, [0.0, 0.0, 0.0]
    for a, b, cc in mesh.f:
        pa, pb, pc = mesh.v[a], mesh.v[b], mesh.v[cc]
        ar = 0.5 * norm(cross(sub(pb, pa), sub(pc, pa)))
        total += ar
        for k in range(3):
            c[k] += ar * (pa[k] + pb[k] + pc[k]) / 3.0
    return total, [x / total for x in c]


def stitch(mesh, rows, closed_rows):
    """Triangulates between consecutive rows of vertex indices. A row of one index is a
    pole (a fan); otherwise consecutive rows have equal length. closed_rows: each row is a
    loop (its last point joins its first)."""
    for r0, r1 in zip(rows, rows[1:]):
        if len(r0) == 1 or len(r1) == 1:
            pole, ring, flip = (r0[0], r1, False) if len(r0) == 1 else (r1[0], r0, True)
            n = len(ring) if closed_rows else len(ring) - 1
            for j in range(n):
                a, b = ring[j], ring[(j + 1) % len(ring)]
                if flip:
                    mesh.tri(pole, b, a)
                else:
                    mesh.tri(pole, a, b)
            continue
        assert len(r0) == len(r1)
        n = len(r0) if closed_rows else len(r0) - 1
        for j in range(n):
            j1 = (j + 1) % len(r0)
            a, b, c, d = r0[j], r0[j1], r1[j1], r1[j]
            mesh.tri(a, b, c)
            mesh.tri(a, c, d)


def smoothstep(e0, e1, x):
    t = min(1.0, max(0.0, (x - e0) / (e1 - e0)))
    return t * t * (3 - 2 * t)


def tube(path, radius, sides):
    """An open tube of `sides` facets along a polyline (radius may be a function of the
    path index): a thin shell, no end caps."""
    m = Mesh()
    rows = []
    for i, p in enumerate(path):
        t = sub(path[min(i + 1, len(path) - 1)], path[max(i - 1, 0)])
        t = [x / norm(t) for x in t]
        ref = [0.0, 0.0, 1.0] if abs(t[2]) < 0.9 else [1.0, 0.0, 0.0]
        u = cross(t, ref)
        u = [x / norm(u) for x in u]
        w = cross(t, u)
        r = radius(i) if callable(radius) else radius
        row = []
        for k in range(sides):
            phi = 2 * math.pi * k / sides
            row.append(m.add([p[j] + r * (math.cos(phi) * u[j] + math.sin(phi) * w[j])
                              for j in range(3)]))
        rows.append(row)
    stitch(m, rows, closed_rows=True)
    return m


# --- the presets' shapes --------------------------------------------------------------------

def leaf():
    """Elliptical leaf 6 x 4 cm (semi-axes 3 cm along x, 2 cm along z), gently domed:
    its sides droop 2 mm (camber across the midrib) and its ends 1 mm."""
    a, b = 0.03, 0.02
    rings, around = 8, 48
    m = Mesh()

    def point(rho, th):
        x, z = rho * a * math.cos(th), rho * b * math.sin(th)
        y = -0.002 * (z / b) ** 2 - 0.001 * (x / a) ** 2
        return [x, y, z]

    rows = [[m.add(point(0, 0))]]
    for k in range(1, rings + 1):
        rho = k / rings
        rows.append([m.add(point(rho, 2 * math.pi * j / around)) for j in range(around)])
    stitch(m, rows, closed_rows=True)
    return m


def rect_grid(w, h, nx, nz):
    """Flat w (x) by h (z) rectangle in the xz plane, nx by nz quads."""
    m = Mesh()
    rows = []
    for i in range(nz + 1):
        z = h * (i / nz - 0.5)
        rows.append([m.add([w * (j / nx - 0.5), 0.0, z]) for j in range(nx + 1)])
    stitch(m, rows, closed_rows=False)
    return m


def paper():
    """A4 sheet, 21 x 29.7 cm, flat, a 14 x 20 grid."""
    return rect_grid(0.21, 0.297, 14, 20)


def card():
    """Playing card (poker size) 6.3 x 8.8 cm with 3 mm rounded corners, flat."""
    w, h, r = 0.063, 0.088, 0.003
    across = 14
    zs = [(-h / 2 + r) + (h - 2 * r) * i / 16 for i in range(17)]
    ends = [(h / 2 - r) + r * math.sin(0.5 * math.pi * k / 4) for k in range(1, 5)]
    zs = sorted(set([-z for z in ends] + zs + ends))
    m = Mesh()
    rows = []
    for z in zs:
        dz = max(0.0, abs(z) - (h / 2 - r))
        half = w / 2 - r + math.sqrt(max(0.0, r * r - dz * dz))
        rows.append([m.add([-half + 2 * half * j / across, 0.0, z]) for j in range(across + 1)])
    stitch(m, rows, closed_rows=False)
    return m


def umbrella():
    """Open umbrella: a spherical-cap canopy 1 m across and 20 cm deep (sphere radius
    0.725 m) of 8 panels that sag slightly between the ribs, apex at y = 0.40 m; a shaft
    (tube, radius 6 mm) from a 5 cm tip above the apex down to y = -0.35 m and a J handle
    (radius 12 mm, hook radius 4.5 cm). All thin shell; the shaft and handle's metal is
    added by the preset's point masses at the landmarks "shaft_middle" and "handle"
    (given in the OBJ header in the file's coordinates)."""
    rim, depth, apex_y = 0.5, 0.2, 0.40
    big = (rim * rim + depth * depth) / (2 * depth)
    theta_max = math.asin(rim / big)
    rings, around, ribs = 10, 48, 8
    centre_y = apex_y - big
    m = Mesh()

    def point(theta, phi):
        sag = 1.0 - 0.025 * (theta / theta_max) * math.sin(ribs / 2 * phi) ** 2
        r = big * sag
        return [r * math.sin(theta) * math.cos(phi), centre_y + r * math.cos(theta),
                r * math.sin(theta) * math.sin(phi)]

    rows = [[m.add(point(0, 0))]]
    for k in range(1, rings + 1):
        th = theta_max * k / rings
        rows.append([m.add(point(th, 2 * math.pi * j / around)) for j in range(around)])
    stitch(m, rows, closed_rows=True)

    bottom = -0.35
    path = [[0.0, apex_y + 0.05 - (apex_y + 0.05 - bottom) * i / 4, 0.0] for i in range(5)]
    hook = 0.045
    for k in range(1, 9):
        beta = math.pi * k / 8
        path.append([hook - hook * math.cos(beta), bottom - hook * math.sin(beta), 0.0])
    m.merge(tube(path, lambda i: 0.006 if i < 4 else 0.012, 8))
    m.landmarks["shaft_middle"] = [0.0, 0.5 * (apex_y + bottom), 0.0]
    m.landmarks["handle"] = [hook, bottom - 0.7 * hook, 0.0]
    return m


def hat():
    """Brimmed felt hat (fedora-like): oval crown 19 x 16 cm, 11 cm tall with a slightly
    domed top, and a 6 cm brim curling up 1 cm at its edge; brim at y = 0 before centring.
    One connected thin surface (open underneath the crown)."""
    ax, az, height, brim = 0.095, 0.08, 0.11, 0.06
    around = 40
    m = Mesh()

    def ring(scale_x, scale_z, y):
        return [m.add([scale_x * math.cos(2 * math.pi * j / around), y,
                       scale_z * math.sin(2 * math.pi * j / around)]) for j in range(around)]

    rows = [[m.add([0.0, height + 0.008, 0.0])]]
    for k in range(1, 5):  # top, domed by 8 mm
        rho = k / 4
        rows.append(ring(rho * ax, rho * az, height + 0.008 * (1 - rho * rho)))
    for k in range(1, 7):  # crown wall, top to bottom
        rows.append(ring(ax, az, height * (1 - k / 6)))
    for k in range(1, 6):  # brim, outward, curling up at the edge
        s = k / 5
        rows.append(ring(ax + brim * s, az + brim * s, 0.01 * s ** 3))
    stitch(m, rows, closed_rows=True)
    return m


def maple_seed():
    """Maple samara: a seed pod (nutlet, about 13 x 9 mm, bulging 2.5 mm) at x = 0..13 mm
    and a wing blade to x = 38 mm, up to 11 mm wide, its straight leading edge at +z; the
    blade twists to 12 degrees nose-up (trailing edge -z lower) from x = 8 to 17 mm so
    that the falling seed is driven to spin about y. Thin shell; the seed's mass is the
    preset's point mass at the landmark "seed" (9.6 mm, 1.2 mm, -2.5 mm before centring;
    the OBJ header gives it in the file's coordinates): inside the pod, toward its outer,
    trailing part, so that the whole samara's centre of mass lies about 30% of the span
    from the root and, chordwise, under the blade's centre of pressure when it falls flat
    (docs/presets.md)."""
    length = 0.038
    nut_c, nut_rx, nut_rz = 0.0065, 0.0065, 0.0045
    wing_start, chord_max = 0.15, 0.015
    pitch = math.radians(12)
    le = 0.0035
    n_rows, across = 30, 9

    def edges(u):
        x = u * length
        top, bot = 0.0, 0.0
        qx = (x - nut_c) / nut_rx
        if abs(qx) < 1:
            half = nut_rz * math.sqrt(1 - qx * qx)
            top, bot = half, -half
        if u > wing_start:
            v = (u - wing_start) / (1 - wing_start)
            c = chord_max * math.sqrt(v * max(0.0, 1 - v ** 4))
            lead = le * (1 - 0.4 * v * v)  # leading edge bends slightly toward the tip
            top, bot = max(top, lead), min(bot, lead - c)
        return top, bot

    def height(x, z, u):
        qx, qz = (x - nut_c) / nut_rx, z / nut_rz
        bulge = 0.0025 * math.sqrt(max(0.0, 1 - qx * qx - qz * qz))
        twist = pitch * smoothstep(0.2, 0.45, u)
        return bulge + (z - le) * math.sin(twist)

    m = Mesh()
    rows = []
    for i in range(n_rows + 1):
        u = 0.5 - 0.5 * math.cos(math.pi * i / n_rows)
        top, bot = edges(u)
        if i == 0 or i == n_rows or top - bot < 1e-9:
            x = u * length
            z = 0.5 * (top + bot) if i else 0.0
            rows.append([m.add([x, height(x, z, u), z])])
            continue
        row = []
        for j in range(across + 1):
            x, z = u * length, top + (bot - top) * j / across
            row.append(m.add([x, height(x, z, u), z]))
        rows.append(row)
    stitch(m, rows, closed_rows=False)
    m.landmarks["seed"] = [0.0096, 0.0012, -0.0025]
    return m


def sphere():
    """Closed sphere of radius 5 cm: an icosphere (icosahedron subdivided 3 times, 1280
    triangles, vertices on the sphere), outward winding, centred on the origin."""
    r = 0.05
    p = (1 + math.sqrt(5)) / 2
    pts = [[-1, p, 0], [1, p, 0], [-1, -p, 0], [1, -p, 0], [0, -1, p], [0, 1, p],
           [0, -1, -p], [0, 1, -p], [p, 0, -1], [p, 0, 1], [-p, 0, -1], [-p, 0, 1]]
    pts = [[x / norm(q) for x in q] for q in pts]
    faces = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9],
             [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6],
             [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    for _ in range(3):
        mid = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                q = [pts[a][k] + pts[b][k] for k in range(3)]
                pts.append([x / norm(q) for x in q])
                mid[key] = len(pts) - 1
            return mid[key]

        nxt = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            nxt += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        faces = nxt
    m = Mesh()
    for q in pts:
        m.add([r * x for x in q])
    for f in faces:
        m.tri(*f)
    return m


SHAPES = {
    "leaf": (leaf, True),
    "paper": (paper, True),
    "card": (card, True),
    "umbrella": (umbrella, True),
    "hat": (hat, True),
    "maple-seed": (maple_seed, True),
    "sphere": (sphere, False),
}


def write_obj(path, name, doc, mesh):
    with open(path, "w", newline="\n") as out:
        out.write("# Hedgehog preset mesh '%s', written by scripts/make_meshes.py.\n" % name)
        for line in doc.strip().splitlines():
            out.write("# %s\n" % line.strip())
        out.write("# Units: metres, y up. %d vertices, %d triangles.\n"
                  % (len(mesh.v), len(mesh.f)))
        for key, p in mesh.landmarks.items():
            out.write("# landmark %s: %s %s %s\n" % ((key,) + tuple(fmt(x) for x in p)))
        out.write("o %s\n" % name)
        for p in mesh.v:
            out.write("v %s %s %s\n" % tuple(fmt(x) for x in p))
        for a, b, c in mesh.f:
            out.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))


def fmt(x):
    s = "%.7f" % x
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def check_presets(presets_dir, landmarks):
    """Every point mass of a preset file must sit on a landmark of its mesh (the positions
    are copied from the OBJ headers into public/presets/NAME.json)."""
    ok = True
    for name, marks in landmarks.items():
        path = os.path.join(presets_dir, name + ".json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            preset = json.load(f)
        for pm in preset.get("pointMasses") or []:
            if not any(max(abs(a - b) for a, b in zip(pm["position"], p)) < 1e-6
                       for p in marks.values()):
                print("WARNING: %s: point mass at %s is on no landmark of the mesh (%s)" % (
                    path, pm["position"], marks))
                ok = False
    return ok


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "public", "meshes")
    os.makedirs(out_dir, exist_ok=True)
    landmarks = {}
    for name, (make, thin) in SHAPES.items():
        mesh = make()
        if thin:
            _, c = area_and_centroid(mesh)
            mesh.translate([-x for x in c])
        area, _ = area_and_centroid(mesh)
        write_obj(os.path.join(out_dir, name + ".obj"), name, make.__doc__, mesh)
        print("%-11s %5d vertices %5d triangles  area %.6g m^2%s" % (
            name, len(mesh.v), len(mesh.f), area,
            "  (centred by %s)" % ", ".join("%.4g" % -x for x in c) if thin else ""))
        for key, p in mesh.landmarks.items():
            print("            landmark %s: [%s]" % (key, ", ".join(fmt(x) for x in p)))
        landmarks[name] = {k: [float(fmt(x)) for x in p] for k, p in mesh.landmarks.items()}
    if not check_presets(os.path.join(root, "public", "presets"), landmarks):
        sys.exit(1)


if __name__ == "__main__":
    main()
