#!/usr/bin/env python3
"""Box cover of the authors' vertical maze (objects/maze.stl as VerticalMaze places it), for
scenarios/data/vertical-maze.yaml.

The maze stands against the wall box (front face x = 0.425). Whatever of the mesh lies behind that
face is inside the wall box already, so only the part in front of it needs a cover:
  1. Put every vertex in the world: p = (0.55, 0.1, 0.85) + Rz(1.57) * (0.15 * v).
  2. Clip each triangle to x <= 0.426 and project the clipped polygon onto the y-z plane.
  3. Mark every 5 mm grid cell that the projected polygon overlaps (exact separating-axis test).
  4. Merge the marked cells of each z row into runs, and equal runs of consecutive rows into
     rectangles; grow each by 2 mm and round outwards to 1 mm.
  5. Each box spans x from the mesh's front (0.3829) less 2 mm, rounded down, to 0.430 (5 mm into
     the wall box).
A pose clear of these boxes and of the wall box is clear of the mesh. tests/taskspace_test.cpp
(VerticalMazeCover) re-checks points sampled on the mesh against the boxes when the reference
data exists. Prints the obstacle lines of the scenario file.

Usage: scripts/vertical-maze-cover.py [--reference DIR]
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_REFERENCE = os.path.join(HERE, "..", "..", "shared", "reference", "fibrationtrees-data")

POSITION = (0.55, 0.1, 0.85)
YAW = 1.57
SCALE = 0.15
X_CUT = 0.426   # clip: the wall box covers x >= 0.425
X_BACK = 0.430  # boxes reach this far into the wall box
CELL = 0.005
GROW = 0.002


def read_ascii_stl(path):
    vertices = [tuple(map(float, line.split()[1:4])) for line in open(path) if line.strip().startswith("vertex")]
    return [vertices[i:i + 3] for i in range(0, len(vertices) - 2, 3)]


def to_world(v):
    c, s = math.cos(YAW), math.sin(YAW)
    x, y, z = (SCALE * k for k in v)
    return (POSITION[0] + c * x - s * y, POSITION[1] + s * x + c * y, POSITION[2] + z)


def clip_below(poly, x_cut):
    """Sutherland-Hodgman against the half-space x <= x_cut."""
    out = []
    for i, p in enumerate(poly):
        q = poly[(i + 1) % len(poly)]
        p_in, q_in = p[0] <= x_cut, q[0] <= x_cut
        if p_in:
            out.append(p)
        if p_in != q_in:
            t = (x_cut - p[0]) / (q[0] - p[0])
            out.append(tuple(p[k] + t * (q[k] - p[k]) for k in range(3)))
    return out


def overlaps_square(poly2, lo, hi):
    """Separating-axis test of a convex polygon (2-D points, possibly degenerate) and a square."""
    xs = [p[0] for p in poly2]
    ys = [p[1] for p in poly2]
    if max(xs) < lo[0] or min(xs) > hi[0] or max(ys) < lo[1] or min(ys) > hi[1]:
        return False
    corners = [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])]
    for i, p in enumerate(poly2):
        q = poly2[(i + 1) % len(poly2)]
        n = (q[1] - p[1], p[0] - q[0])
        if abs(n[0]) + abs(n[1]) < 1e-15:
            continue
        a = [n[0] * v[0] + n[1] * v[1] for v in poly2]
        b = [n[0] * v[0] + n[1] * v[1] for v in corners]
        if max(a) < min(b) - 1e-15 or max(b) < min(a) - 1e-15:
            return False
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reference", default=DEFAULT_REFERENCE)
    args = ap.parse_args()
    stl = os.path.join(args.reference, "objects", "maze.stl")
    if not os.path.exists(stl):
        print(f"reference data absent ({stl})", file=sys.stderr)
        return 0
    triangles = [[to_world(v) for v in t] for t in read_ascii_stl(stl)]
    x_front = min(p[0] for t in triangles for p in t)
    y0 = min(p[1] for t in triangles for p in t) - CELL
    z0 = min(p[2] for t in triangles for p in t) - CELL
    marked = set()
    for t in triangles:
        poly = clip_below(t, X_CUT)
        if not poly:
            continue
        poly2 = [(p[1], p[2]) for p in poly]
        i_lo = int(math.floor((min(p[0] for p in poly2) - y0) / CELL))
        i_hi = int(math.floor((max(p[0] for p in poly2) - y0) / CELL))
        j_lo = int(math.floor((min(p[1] for p in poly2) - z0) / CELL))
        j_hi = int(math.floor((max(p[1] for p in poly2) - z0) / CELL))
        for i in range(i_lo, i_hi + 1):
            for j in range(j_lo, j_hi + 1):
                if (i, j) in marked:
                    continue
                lo = (y0 + i * CELL, z0 + j * CELL)
                if overlaps_square(poly2, lo, (lo[0] + CELL, lo[1] + CELL)):
                    marked.add((i, j))
    # Runs per row, then equal runs of consecutive rows merged into rectangles.
    rows = {}
    for i, j in marked:
        rows.setdefault(j, []).append(i)
    runs_of = {}
    for j, cells in rows.items():
        cells.sort()
        runs, start = [], cells[0]
        for a, b in zip(cells, cells[1:] + [None]):
            if b != a + 1:
                runs.append((start, a))
                start = b
        runs_of[j] = runs
    open_rects, rects = {}, []
    for j in sorted(runs_of) + [max(runs_of) + 2]:
        runs = set(runs_of.get(j, []))
        for run in list(open_rects):
            if run not in runs or open_rects[run][1] != j - 1:
                rects.append((run, open_rects.pop(run)))
        for run in runs:
            if run in open_rects:
                open_rects[run] = (open_rects[run][0], j)
            else:
                open_rects[run] = (j, j)
    x_lo = math.floor((x_front - GROW) * 1000) / 1000
    lines = []
    for (i_a, i_b), (j_a, j_b) in sorted(rects, key=lambda r: (r[1][0], r[0][0])):
        ylo = math.floor((y0 + i_a * CELL - GROW) * 1000) / 1000
        yhi = math.ceil((y0 + (i_b + 1) * CELL + GROW) * 1000) / 1000
        zlo = math.floor((z0 + j_a * CELL - GROW) * 1000) / 1000
        zhi = math.ceil((z0 + (j_b + 1) * CELL + GROW) * 1000) / 1000
        lines.append((ylo, yhi, zlo, zhi))
    print(f"# {len(lines)} boxes, x [{x_lo:.3f}, {X_BACK:.3f}], from {len(marked)} marked {CELL * 1000:.0f} mm cells")
    for k, (ylo, yhi, zlo, zhi) in enumerate(lines, 1):
        c = ((x_lo + X_BACK) / 2, (ylo + yhi) / 2, (zlo + zhi) / 2)
        size = (X_BACK - x_lo, yhi - ylo, zhi - zlo)
        print(f"  Maze{k:02d}: {{name: Maze{k:02d}, type: box, position: [{c[0]:.4f}, {c[1]:.4f}, {c[2]:.4f}], "
              f"size: [{size[0]:.3f}, {size[1]:.3f}, {size[2]:.3f}]}}  # y [{ylo:.3f}, {yhi:.3f}] z [{zlo:.3f}, {zhi:.3f}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
