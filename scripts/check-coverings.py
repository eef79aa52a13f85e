#!/usr/bin/env python3
"""Checks the primitive collision geometry of fibtree's own URDF files against the reference data.

fibtree's robots and obstacles in scenarios/data/{robots,objects} replace the authors' meshes
(STL/OBJ) with boxes, cylinders and spheres. This script verifies, link by link, that

  1. coverage: every point sampled on the reference's collision geometry of a link (mesh
     vertices plus points on every triangle, `--step` apart; reference primitives are sampled
     on their surfaces) lies inside one of our primitives of the link of the same name
     (within --tol), after each geometry's scale and origin;
  2. overshoot: how far our geometry sticks out. "bounds" is how far the union's bounding box
     exceeds the mesh's on its worst side; "surface" is the largest (and 95th percentile)
     distance from a point of the union's boundary (points on our primitives' surfaces that are
     not inside another primitive of the link) to the nearest mesh sample. Boundary points that
     the mesh walls in on at least 5 of the 6 axis directions (a cap over the open end of a tube,
     a face inside a closed hull) are not counted: there the primitive fills the mesh's inside;
  3. the joint chain (names, types, parent/child links, origins, axes, limits) is identical.

Needs only python3 (no numpy) and the reference data; ships no test data. If the reference
folder is absent it says so and exits 0. Exit status 1 if any sample is uncovered or a joint
differs. Usage:

  scripts/check-coverings.py                         # all files, reference under ../shared
  scripts/check-coverings.py robots/forklift.urdf    # one file
  scripts/check-coverings.py --reference DIR --data DIR --step 0.01
"""
import argparse
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
DEFAULT_REFERENCE = os.path.join(REPO, "..", "shared", "reference", "fibrationtrees-data")
DEFAULT_DATA = os.path.join(REPO, "scenarios", "data")

# File -> sampling step (m) on the reference geometry; large obstacles use a coarser step.
FILES = [
    ("robots/zeppelin_with_joints.urdf", 0.003),
    ("robots/dddk_with_joints.urdf", 0.005),
    ("robots/forklift.urdf", 0.01),
    ("robots/lifttruck.urdf", 0.01),
    ("robots/kuka_lwr/kuka_endeffector_mobile.urdf", 0.005),
    ("robots/kuka_lwr/kuka_endeffector.urdf", 0.005),
    ("robots/kuka_lwr/kuka_mobile_base_only.urdf", 0.005),
    ("objects/pipe.urdf", 0.05),
    ("objects/warehouse.urdf", 0.05),
]

# ---------------------------------------------------------------------------------------------
# Rigid transforms: (R, t) with R a 3x3 tuple of rows.


def rpy_matrix(r, p, y):
    """URDF rpy: fixed axes roll (x), then pitch (y), then yaw (z): R = Rz * Ry * Rx."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


def compose(a, b):
    (ra, ta), (rb, tb) = a, b
    r = tuple(tuple(sum(ra[i][k] * rb[k][j] for k in range(3)) for j in range(3)) for i in range(3))
    t = tuple(sum(ra[i][k] * tb[k] for k in range(3)) + ta[i] for i in range(3))
    return r, t


def inverse(a):
    r, t = a
    rt = tuple(tuple(r[j][i] for j in range(3)) for i in range(3))
    return rt, tuple(-sum(rt[i][k] * t[k] for k in range(3)) for i in range(3))


def apply(a, p):
    r, t = a
    return (r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2] + t[0],
            r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2] + t[1],
            r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2] + t[2])


IDENTITY = (((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), (0.0, 0.0, 0.0))

# ---------------------------------------------------------------------------------------------
# URDF


def floats(text, n, default):
    if text is None:
        return default
    v = tuple(float(x) for x in text.split())
    if len(v) != n:
        raise ValueError("expected %d numbers, got '%s'" % (n, text))
    return v


def origin_of(elem):
    o = elem.find("origin") if elem is not None else None
    if o is None:
        return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    return floats(o.get("xyz"), 3, (0.0, 0.0, 0.0)), floats(o.get("rpy"), 3, (0.0, 0.0, 0.0))


def transform_of(xyz, rpy):
    return rpy_matrix(*rpy), tuple(xyz)


def parse_urdf(path):
    root = ET.parse(path).getroot()
    links = {}
    for link in root.findall("link"):
        geoms = []
        for c in link.findall("collision"):
            xyz, rpy = origin_of(c)
            g = c.find("geometry")
            kids = list(g) if g is not None else []
            if not kids:
                continue
            k = kids[0]
            if k.tag == "box":
                geoms.append({"type": "box", "size": floats(k.get("size"), 3, None)})
            elif k.tag == "cylinder":
                geoms.append({"type": "cylinder", "radius": float(k.get("radius")), "length": float(k.get("length"))})
            elif k.tag == "sphere":
                geoms.append({"type": "sphere", "radius": float(k.get("radius"))})
            elif k.tag == "mesh":
                geoms.append({"type": "mesh", "filename": k.get("filename"), "scale": floats(k.get("scale"), 3, (1.0, 1.0, 1.0))})
            else:
                raise ValueError("%s: unknown geometry <%s>" % (path, k.tag))
            geoms[-1]["pose"] = transform_of(xyz, rpy)
            geoms[-1]["origin"] = (xyz, rpy)
        links[link.get("name")] = geoms
    joints = []
    for j in root.findall("joint"):
        lim = j.find("limit")
        axis = j.find("axis")
        joints.append({
            "name": j.get("name"), "type": j.get("type"),
            "parent": j.find("parent").get("link"), "child": j.find("child").get("link"),
            "origin": origin_of(j),
            "axis": floats(axis.get("xyz"), 3, (1.0, 0.0, 0.0)) if axis is not None else (1.0, 0.0, 0.0),
            "limit": None if lim is None else (float(lim.get("lower", "0")), float(lim.get("upper", "0"))),
        })
    return links, joints


# ---------------------------------------------------------------------------------------------
# Meshes


def load_stl(path):
    data = open(path, "rb").read()
    tris = []
    if data[:5] == b"solid" and b"facet" in data[:400]:
        pts = [tuple(float(x) for x in line.split()[1:4]) for line in data.decode(errors="ignore").splitlines()
               if line.strip().startswith("vertex")]
        return [(pts[i], pts[i + 1], pts[i + 2]) for i in range(0, len(pts) - 2, 3)]
    n = struct.unpack("<I", data[80:84])[0]
    for i in range(n):
        v = struct.unpack("<12f", data[84 + 50 * i:84 + 50 * i + 48])
        tris.append((v[3:6], v[6:9], v[9:12]))
    return tris


def load_obj(path):
    verts, tris = [], []
    for line in open(path, errors="ignore"):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            verts.append(tuple(float(x) for x in t[1:4]))
        elif t[0] == "f":
            idx = []
            for s in t[1:]:
                k = int(s.split("/")[0])
                idx.append(k - 1 if k > 0 else len(verts) + k)
            for j in range(1, len(idx) - 1):  # fan triangulation
                tris.append((verts[idx[0]], verts[idx[j]], verts[idx[j + 1]]))
    return tris


def sample_triangle(a, b, c, step, out):
    """Vertices plus a grid over the triangle, about `step` apart along both edges from a."""
    nu = max(1, int(math.ceil(math.dist(a, b) / step)))
    nv = max(1, int(math.ceil(math.dist(a, c) / step)))
    for i in range(nu + 1):
        u = i / nu
        for j in range(nv + 1):
            v = j / nv
            if u + v > 1.0 + 1e-12:
                break
            out.append((a[0] + u * (b[0] - a[0]) + v * (c[0] - a[0]),
                        a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]),
                        a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2])))
    # the third edge (b-c) is not on the (u, v) grid when nu != nv: sample it too
    n = max(1, int(math.ceil(math.dist(b, c) / step)))
    for i in range(n + 1):
        s = i / n
        out.append(tuple(b[k] + s * (c[k] - b[k]) for k in range(3)))


def primitive_surface(g, step, cap=150):
    """Points on a primitive's surface in its own frame."""
    pts = []
    if g["type"] == "box":
        hx, hy, hz = (s / 2 for s in g["size"])
        h = (hx, hy, hz)
        for axis in range(3):
            a1, a2 = [k for k in range(3) if k != axis]
            n1 = min(cap, max(1, int(math.ceil(2 * h[a1] / step))))
            n2 = min(cap, max(1, int(math.ceil(2 * h[a2] / step))))
            for sign in (-1.0, 1.0):
                for i in range(n1 + 1):
                    for j in range(n2 + 1):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = sign * h[axis]
                        p[a1] = -h[a1] + 2 * h[a1] * i / n1
                        p[a2] = -h[a2] + 2 * h[a2] * j / n2
                        pts.append(tuple(p))
    elif g["type"] == "cylinder":
        r, hl = g["radius"], g["length"] / 2
        na = min(4 * cap, max(8, int(math.ceil(2 * math.pi * r / step))))
        nz = min(cap, max(1, int(math.ceil(2 * hl / step))))
        nr = min(cap, max(1, int(math.ceil(r / step))))
        for i in range(na):
            ca, sa = math.cos(2 * math.pi * i / na), math.sin(2 * math.pi * i / na)
            for j in range(nz + 1):
                pts.append((r * ca, r * sa, -hl + 2 * hl * j / nz))
            for k in range(nr + 1):
                for z in (-hl, hl):
                    pts.append((r * k / nr * ca, r * k / nr * sa, z))
    elif g["type"] == "sphere":
        r = g["radius"]
        n = min(cap, max(6, int(math.ceil(math.pi * r / step))))
        for i in range(n + 1):
            th = math.pi * i / n
            m = max(1, int(round(2 * n * math.sin(th))))
            for j in range(m):
                ph = 2 * math.pi * j / m
                pts.append((r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph), r * math.cos(th)))
    return pts


def reference_samples(geoms, urdf_dir, step):
    """Points (link frame) on the reference collision geometry of one link, and the file names."""
    pts, names, tris_out = [], [], []
    for g in geoms:
        if g["type"] == "mesh":
            f = g["filename"]
            if f.startswith("package://"):
                f = f.split("/", 3)[3]
            path = os.path.join(urdf_dir, f)
            tris = load_stl(path) if path.lower().endswith(".stl") else load_obj(path)
            s = g["scale"]
            local = []
            for a, b, c in tris:
                sa = (a[0] * s[0], a[1] * s[1], a[2] * s[2])
                sb = (b[0] * s[0], b[1] * s[1], b[2] * s[2])
                sc = (c[0] * s[0], c[1] * s[1], c[2] * s[2])
                sample_triangle(sa, sb, sc, step, local)
                tris_out.append(tuple(apply(g["pose"], v) for v in (sa, sb, sc)))
            names.append("%s x%s (%d tris)" % (g["filename"], "/".join("%g" % x for x in s), len(tris)))
        else:
            local = primitive_surface(g, step, cap=400)
            names.append(describe(g))
        pts.extend(apply(g["pose"], p) for p in local)
    return pts, names, tris_out


def describe(g):
    if g["type"] == "box":
        return "box %s" % " x ".join("%g" % x for x in g["size"])
    if g["type"] == "cylinder":
        return "cylinder r %g l %g" % (g["radius"], g["length"])
    if g["type"] == "sphere":
        return "sphere r %g" % g["radius"]
    return "mesh %s" % g["filename"]


# ---------------------------------------------------------------------------------------------
# Primitive queries (our geometry)


class Prim:
    def __init__(self, g):
        self.g = g
        self.inv = inverse(g["pose"])
        corners = []
        if g["type"] == "box":
            h = [s / 2 for s in g["size"]]
            corners = [(sx * h[0], sy * h[1], sz * h[2]) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        elif g["type"] == "cylinder":
            r, hl = g["radius"], g["length"] / 2
            corners = [(sx * r, sy * r, sz * hl) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        elif g["type"] == "sphere":
            r = g["radius"]
            corners = [(sx * r, sy * r, sz * r) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        w = [apply(g["pose"], c) for c in corners]
        self.lo = tuple(min(p[k] for p in w) for k in range(3))
        self.hi = tuple(max(p[k] for p in w) for k in range(3))

    def distance(self, p):
        """Distance from p to the primitive (0 inside); negative depth inside, for boxes/cylinders/spheres."""
        q = apply(self.inv, p)
        g = self.g
        if g["type"] == "box":
            d = [abs(q[k]) - g["size"][k] / 2 for k in range(3)]
            out = math.sqrt(sum(max(0.0, x) ** 2 for x in d))
            return out if out > 0 else max(d)
        if g["type"] == "cylinder":
            dr = math.hypot(q[0], q[1]) - g["radius"]
            dz = abs(q[2]) - g["length"] / 2
            out = math.hypot(max(0.0, dr), max(0.0, dz))
            return out if out > 0 else max(dr, dz)
        return math.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2) - g["radius"]


def closest_on_triangle(p, a, b, c):
    """Closest point to p on triangle abc (Ericson, Real-Time Collision Detection, 5.1.5)."""
    sub = lambda u, v: (u[0] - v[0], u[1] - v[1], u[2] - v[2])
    dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    along = lambda u, d, t: (u[0] + t * d[0], u[1] + t * d[1], u[2] + t * d[2])  # u + t d
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0:
        return a
    bp = sub(p, b)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3:
        return b
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        return along(a, ab, d1 / (d1 - d3))
    cp = sub(p, c)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6:
        return c
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        return along(a, ac, d2 / (d2 - d6))
    va = d3 * d6 - d5 * d4
    if va <= 0 and (d4 - d3) >= 0 and (d5 - d6) >= 0:
        return along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)))
    denom = 1.0 / (va + vb + vc)
    return along(along(a, ab, vb * denom), ac, vc * denom)


class TriangleIndex:
    """Triangles bucketed by their bounding boxes, for exact point-to-surface distances."""

    def __init__(self, tris, cell):
        self.cell = cell
        self.tris = tris
        self.buckets = {}
        for i, t in enumerate(tris):
            lo = [int(math.floor(min(v[k] for v in t) / cell)) for k in range(3)]
            hi = [int(math.floor(max(v[k] for v in t) / cell)) for k in range(3)]
            for a in range(lo[0], hi[0] + 1):
                for b in range(lo[1], hi[1] + 1):
                    for c in range(lo[2], hi[2] + 1):
                        self.buckets.setdefault((a, b, c), []).append(i)

    def distance(self, p, max_rings):
        k0 = [int(math.floor(p[k] / self.cell)) for k in range(3)]
        best, seen = math.inf, set()
        for ring in range(max_rings + 1):
            if (ring - 1) * self.cell > best:
                break
            for i in range(-ring, ring + 1):
                for j in range(-ring, ring + 1):
                    for k in range(-ring, ring + 1):
                        if max(abs(i), abs(j), abs(k)) != ring:
                            continue
                        for t in self.buckets.get((k0[0] + i, k0[1] + j, k0[2] + k), ()):
                            if t in seen:
                                continue
                            seen.add(t)
                            q = closest_on_triangle(p, *self.tris[t])
                            best = min(best, math.dist(p, q))
        return best


class PrimIndex:
    """Primitives bucketed by their bounding boxes on a uniform grid, for point queries."""

    def __init__(self, prims, cell):
        self.cell = cell
        self.buckets = {}
        for i, q in enumerate(prims):
            lo = [int(math.floor(q.lo[k] / cell)) for k in range(3)]
            hi = [int(math.floor(q.hi[k] / cell)) for k in range(3)]
            for a in range(lo[0], hi[0] + 1):
                for b in range(lo[1], hi[1] + 1):
                    for c in range(lo[2], hi[2] + 1):
                        self.buckets.setdefault((a, b, c), []).append(i)

    def near(self, p):
        return self.buckets.get((int(math.floor(p[0] / self.cell)), int(math.floor(p[1] / self.cell)),
                                 int(math.floor(p[2] / self.cell))), ())


def near_aabb(prim, p, tol):
    return all(prim.lo[k] - tol <= p[k] <= prim.hi[k] + tol for k in range(3))


class Grid:
    """Hash grid over points for nearest-point distances."""

    def __init__(self, pts, cell):
        self.cell = cell
        self.cells = {}
        for p in pts:
            self.cells.setdefault(self.key(p), []).append(p)

    def key(self, p):
        return (int(math.floor(p[0] / self.cell)), int(math.floor(p[1] / self.cell)), int(math.floor(p[2] / self.cell)))

    def nearest(self, p, max_rings):
        kx, ky, kz = self.key(p)
        best = math.inf
        for ring in range(max_rings + 1):
            if (ring - 1) * self.cell > best:
                break
            for i in range(-ring, ring + 1):
                for j in range(-ring, ring + 1):
                    for k in range(-ring, ring + 1):
                        if max(abs(i), abs(j), abs(k)) != ring:
                            continue
                        for q in self.cells.get((kx + i, ky + j, kz + k), ()):
                            d = (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 + (p[2] - q[2]) ** 2
                            if d < best * best:
                                best = math.sqrt(d)
        return best

    def hit(self, p, axis, sign, reach, bounds):
        """Whether a ray from p along +-axis passes within half a cell of a sample before leaving bounds."""
        q = list(p)
        r2 = (0.75 * self.cell) ** 2
        while bounds[0][axis] - self.cell <= q[axis] <= bounds[1][axis] + self.cell:
            q[axis] += sign * 0.5 * self.cell
            kx, ky, kz = self.key(q)
            for i in (-1, 0, 1):
                for j in (-1, 0, 1):
                    for k in (-1, 0, 1):
                        for m in self.cells.get((kx + i, ky + j, kz + k), ()):
                            if (q[0] - m[0]) ** 2 + (q[1] - m[1]) ** 2 + (q[2] - m[2]) ** 2 < r2:
                                return True
        return False

    def enclosed(self, p, bounds):
        """Walled in by the mesh on at least 5 of the 6 axis directions (inside a hollow or an open-ended tube)."""
        misses = 0
        for axis in range(3):
            for sign in (-1.0, 1.0):
                if not self.hit(p, axis, sign, None, bounds):
                    misses += 1
                    if misses > 1:
                        return False
        return True


# ---------------------------------------------------------------------------------------------


def check_file(rel, step, args):
    ours_path = os.path.join(args.data, rel)
    ref_path = os.path.join(args.reference, rel)
    print("== %s" % rel)
    if not os.path.isfile(ours_path):
        print("   MISSING our file %s" % ours_path)
        return False
    if not os.path.isfile(ref_path):
        print("   no reference file %s: skipped" % ref_path)
        return True
    ours_links, ours_joints = parse_urdf(ours_path)
    ref_links, ref_joints = parse_urdf(ref_path)
    ok = True
    # 3. joint chain
    ours_by_name = {j["name"]: j for j in ours_joints}
    diffs = []
    for rj in ref_joints:
        oj = ours_by_name.get(rj["name"])
        if oj is None:
            diffs.append("joint %s missing" % rj["name"])
            continue
        for key in ("type", "parent", "child", "axis", "limit", "origin"):
            a, b = rj[key], oj[key]
            if key == "origin":
                a, b = a[0] + a[1], b[0] + b[1]
            if key in ("axis", "limit", "origin") and a is not None and b is not None:
                same = len(a) == len(b) and all(abs(x - y) < 1e-9 for x, y in zip(a, b))
            else:
                same = a == b
            if not same:
                diffs.append("joint %s: %s %s (reference) vs %s (ours)" % (rj["name"], key, a, b))
    extra = [j["name"] for j in ours_joints if j["name"] not in {r["name"] for r in ref_joints}]
    if extra:
        diffs.append("joints not in the reference: %s" % ", ".join(extra))
    if [j["name"] for j in ref_joints] != [j["name"] for j in ours_joints]:
        diffs.append("joint order differs")
    if diffs:
        ok = False
        for d in diffs:
            print("   CHAIN  %s" % d)
    else:
        print("   chain: %d joints identical (names, types, links, origins, axes, limits)" % len(ref_joints))
    # 1./2. per link
    for link, geoms in ref_links.items():
        if not geoms:
            if ours_links.get(link):
                print("   link %-26s reference has no collision geometry; ours has %d" % (link, len(ours_links[link])))
            continue
        pts, names, tris = reference_samples(geoms, os.path.dirname(ref_path), step)
        prims = [Prim(g) for g in ours_links.get(link, []) if g["type"] != "mesh"]
        meshes = [g for g in ours_links.get(link, []) if g["type"] == "mesh"]
        print("   link %s: reference %s" % (link, "; ".join(names)))
        if meshes:
            print("      FAIL ours still has meshes: %s" % ", ".join(g["filename"] for g in meshes))
            ok = False
        if not prims:
            print("      FAIL no primitives")
            ok = False
            continue
        lo = tuple(min(p[k] for p in pts) for k in range(3))
        hi = tuple(max(p[k] for p in pts) for k in range(3))
        uncovered, worst = 0, 0.0
        ext = max(max(q.hi[k] - q.lo[k] for k in range(3)) for q in prims)
        index = PrimIndex(prims, max(0.05, min(0.5, ext / 8)))
        for p in pts:
            if any(near_aabb(prims[i], p, args.tol) and prims[i].distance(p) <= args.tol for i in index.near(p)):
                continue
            d = min(q.distance(p) for q in prims)
            uncovered += 1
            worst = max(worst, d)
        ulo = tuple(min(q.lo[k] for q in prims) for k in range(3))
        uhi = tuple(max(q.hi[k] for q in prims) for k in range(3))
        bounds_over = max(max(lo[k] - ulo[k], uhi[k] - hi[k]) for k in range(3))
        # union boundary points -> distance to the nearest reference sample
        cell = max(step * 4, 0.01)
        grid = Grid(pts, cell)
        tindex = TriangleIndex(tris, cell) if tris and len(tris) * 4 > 0 and all(g["type"] == "mesh" for g in geoms) else None
        over = []
        for i, q in enumerate(prims):
            mine = []
            for s in primitive_surface(q.g, max(step * 2, 0.002), cap=60 if len(prims) > 40 else 150):
                p = apply(q.g["pose"], s)
                if any(j != i and near_aabb(prims[j], p, 0) and prims[j].distance(p) < -args.tol for j in index.near(p)):
                    continue
                d = tindex.distance(p, args.max_rings) if tindex else grid.nearest(p, args.max_rings)
                if d > 2 * cell and grid.enclosed(p, (lo, hi)):
                    continue  # inside the mesh's hull, not an overshoot
                mine.append((d, p))
            if args.verbose and mine:
                m = max(mine)
                ds = sorted(d for d, _ in mine)
                print("      %2d %-34s at %s: surface overshoot max %.3f (at %.3f, %.3f, %.3f), median %.3f, %d points" %
                      (i, describe(q.g), "(%.3f, %.3f, %.3f)" % q.g["origin"][0], m[0], *m[1], ds[len(ds) // 2], len(ds)))
            over.extend(mine)
        over.sort()
        where = over[-1][1] if over else None
        over = [d for d, _ in over]
        limit = args.max_rings * cell
        fmt_d = lambda d: ("> %.3f" % limit) if math.isinf(d) else "%.3f" % d
        p95 = over[int(0.95 * (len(over) - 1))] if over else 0.0
        print("      mesh bounds   x[%.4f, %.4f] y[%.4f, %.4f] z[%.4f, %.4f] (%.4f x %.4f x %.4f)" %
              (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]))
        print("      ours (%2d)     x[%.4f, %.4f] y[%.4f, %.4f] z[%.4f, %.4f]" %
              (len(prims), ulo[0], uhi[0], ulo[1], uhi[1], ulo[2], uhi[2]))
        status = "covered" if uncovered == 0 else "UNCOVERED %d of %d samples, worst %.4f m outside" % (uncovered, len(pts), worst)
        print("      %s: %d samples; overshoot bounds %.4f m, surface max %s m (at %s), p95 %s m" %
              (status, len(pts), bounds_over, fmt_d(over[-1]) if over else "0",
               "(%.3f, %.3f, %.3f)" % where if where else "-", fmt_d(p95)))
        if uncovered:
            ok = False
    for link in ours_links:
        if link not in ref_links:
            print("   link %s is not in the reference" % link)
            ok = False
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="*", help="paths relative to the data folder (default: all)")
    ap.add_argument("--reference", default=DEFAULT_REFERENCE, help="the authors' data/ folder")
    ap.add_argument("--data", default=DEFAULT_DATA, help="fibtree's scenarios/data folder")
    ap.add_argument("--step", type=float, default=None, help="sampling step (m), overrides the per-file default")
    ap.add_argument("--tol", type=float, default=5e-4, help="coverage tolerance (m)")
    ap.add_argument("-v", "--verbose", action="store_true", help="overshoot per primitive")
    ap.add_argument("--max-rings", type=int, default=12, help="overshoot search radius in grid cells")
    args = ap.parse_args()
    if not os.path.isdir(args.reference):
        print("reference data absent (%s): nothing to check" % args.reference)
        return 0
    steps = dict(FILES)
    files = args.files or [f for f, _ in FILES]
    ok = True
    for rel in files:
        ok = check_file(rel, args.step or steps.get(rel, 0.01), args) and ok
    print("all covered, chains identical" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
