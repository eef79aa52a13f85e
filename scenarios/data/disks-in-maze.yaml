# Disks in Maze (paper Fig. "overhead" (d)).
# Two disks (radius 0.8, height 0.3, so they fill the slab z in [-0.15, 0.15]) swap places through
# a walled maze: R1 starts in the opening of the west wall, at (-11, -2); R2 starts at (3, -11),
# just inside the gap in the south wall. Root only, exact goal. Bounds [-12, 12]^2. No floor: the
# original has none.
#
# The original maze is a triangle mesh (objects/maze.stl, 418 triangles; URDF maze_horizontal:
# scale 4, rpy (1.57, 0, 0), origin (0, 0, -1.5); scenario position (0.55, 0.1, 0.85)). This build
# has no mesh obstacles yet, so the maze below is a set of axis-aligned boxes that COVER the mesh
# wherever it meets the disks' slab; a path that is collision-free here is also collision-free
# against the mesh (the converse need not hold: the boxes are at most ~0.13 m fatter than the walls).
#
# How the boxes were made (one-off script, not kept in the repository):
#   1. Put every mesh vertex in the world: p = position + origin + Rz*Ry*Rx(rpy) * (4 * v).
#      The result's bounds, x [-12.04, 13.08], y [-12.63, 12.48], z [-0.73, 3.81], match the notes.
#   2. Clip each triangle to the slab z in [-0.2, 0.2] (0.05 wider than the disks on each side)
#      and project the clipped polygons onto the xy plane (112 triangles reach the slab).
#   3. Mark every 0.05 m grid cell that an exact polygon/square overlap test says is touched.
#      The walls come out hollow (the mesh is a surface); cells enclosed by wall faces, i.e. free
#      cells not connected to the open space around the maze, were filled in too.
#   4. Cover the marked cells with maximal rectangles (greedy set cover), letting a rectangle take
#      in unmarked cells at most one cell (0.05 m) from a marked one so that the walls' small
#      wiggles do not split them into many pieces; then drop rectangles covered by others.
#   5. Grow each rectangle by 0.02 m on every side and round its edges outwards to 0.01 m.
# Each box spans z in [-0.4, 1.5] (the walls' own height; anything covering the slab would do).
# The comment after each box gives its footprint. Boxes overlap; that is harmless.
# tests/maze_coverage_test.cpp re-checks the cover against the mesh when the reference data exists.
# Openings that remain: west wall y in [-3.88, 0.03], south wall x in [0.72, 4.48].
name: DisksInMaze
world:
  gravity: [0, 0, 0]

obstacles:
  Maze01: {name: Maze01, type: box, position: [-11.4, 1.275, 0.55], size: [0.84, 2.49, 1.9]}    # x [-11.82, -10.98] y [0.03, 2.52]
  Maze02: {name: Maze02, type: box, position: [-11.35, -5.1, 0.55], size: [0.84, 2.44, 1.9]}    # x [-11.77, -10.93] y [-6.32, -3.88]
  Maze03: {name: Maze03, type: box, position: [-11.35, 5.55, 0.55], size: [0.74, 11.04, 1.9]}    # x [-11.72, -10.98] y [0.03, 11.07]
  Maze04: {name: Maze04, type: box, position: [-11.325, -8.075, 0.55], size: [0.69, 8.39, 1.9]}    # x [-11.67, -10.98] y [-12.27, -3.88]
  Maze05: {name: Maze05, type: box, position: [-11.325, 6.2, 0.55], size: [0.69, 12.34, 1.9]}    # x [-11.67, -10.98] y [0.03, 12.37]
  Maze06: {name: Maze06, type: box, position: [-5.475, -11.925, 0.55], size: [12.39, 0.69, 1.9]}    # x [-11.67, 0.72] y [-12.27, -11.58]
  Maze07: {name: Maze07, type: box, position: [0.125, 12.0, 0.55], size: [23.59, 0.64, 1.9]}    # x [-11.67, 11.92] y [11.68, 12.32]
  Maze08: {name: Maze08, type: box, position: [0.625, 11.975, 0.55], size: [24.59, 0.59, 1.9]}    # x [-11.67, 12.92] y [11.68, 12.27]
  Maze09: {name: Maze09, type: box, position: [-10.425, 0.15, 0.55], size: [2.09, 0.84, 1.9]}    # x [-11.47, -9.38] y [-0.27, 0.57]
  Maze10: {name: Maze10, type: box, position: [-8.975, 0.225, 0.55], size: [3.09, 0.79, 1.9]}    # x [-10.52, -7.43] y [-0.17, 0.62]
  Maze11: {name: Maze11, type: box, position: [-7.375, -6.475, 0.55], size: [0.79, 3.09, 1.9]}    # x [-7.77, -6.98] y [-8.02, -4.93]
  Maze12: {name: Maze12, type: box, position: [-7.35, 4.6, 0.55], size: [0.84, 1.14, 1.9]}    # x [-7.77, -6.93] y [4.03, 5.17]
  Maze13: {name: Maze13, type: box, position: [-7.375, -5.825, 0.55], size: [0.69, 4.39, 1.9]}    # x [-7.72, -7.03] y [-8.02, -3.63]
  Maze14: {name: Maze14, type: box, position: [-7.375, 6.175, 0.55], size: [0.69, 4.29, 1.9]}    # x [-7.72, -7.03] y [4.03, 8.32]
  Maze15: {name: Maze15, type: box, position: [0.575, -3.925, 0.55], size: [16.59, 0.59, 1.9]}    # x [-7.72, 8.87] y [-4.22, -3.63]
  Maze16: {name: Maze16, type: box, position: [0.575, 8.0, 0.55], size: [16.59, 0.64, 1.9]}    # x [-7.72, 8.87] y [7.68, 8.32]
  Maze17: {name: Maze17, type: box, position: [-3.55, -10.95, 0.55], size: [0.74, 2.74, 1.9]}    # x [-3.92, -3.18] y [-12.32, -9.58]
  Maze18: {name: Maze18, type: box, position: [-3.5, -9.95, 0.55], size: [0.64, 4.74, 1.9]}    # x [-3.82, -3.18] y [-12.32, -7.58]
  Maze19: {name: Maze19, type: box, position: [0.5, -7.9, 0.55], size: [8.64, 0.64, 1.9]}    # x [-3.82, 4.82] y [-8.22, -7.58]
  Maze20: {name: Maze20, type: box, position: [-1.55, 4.1, 0.55], size: [3.94, 0.74, 1.9]}    # x [-3.52, 0.42] y [3.73, 4.47]
  Maze21: {name: Maze21, type: box, position: [-0.275, -11.9, 0.55], size: [1.99, 0.84, 1.9]}    # x [-1.27, 0.72] y [-12.32, -11.48]
  Maze22: {name: Maze22, type: box, position: [0.575, -1.3, 0.55], size: [0.79, 5.94, 1.9]}    # x [0.18, 0.97] y [-4.27, 1.67]
  Maze23: {name: Maze23, type: box, position: [0.575, 0.075, 0.55], size: [0.69, 8.69, 1.9]}    # x [0.23, 0.92] y [-4.27, 4.42]
  Maze24: {name: Maze24, type: box, position: [4.5, 1.6, 0.55], size: [0.84, 5.24, 1.9]}    # x [4.08, 4.92] y [-1.02, 4.22]
  Maze25: {name: Maze25, type: box, position: [4.525, -0.025, 0.55], size: [0.79, 8.49, 1.9]}    # x [4.13, 4.92] y [-4.27, 4.22]
  Maze26: {name: Maze26, type: box, position: [4.575, -3.35, 0.55], size: [0.89, 1.84, 1.9]}    # x [4.13, 5.02] y [-4.27, -2.43]
  Maze27: {name: Maze27, type: box, position: [6.025, -3.85, 0.55], size: [3.79, 0.74, 1.9]}    # x [4.13, 7.92] y [-4.22, -3.48]
  Maze28: {name: Maze28, type: box, position: [6.5, -3.875, 0.55], size: [4.74, 0.69, 1.9]}    # x [4.13, 8.87] y [-4.22, -3.53]
  Maze29: {name: Maze29, type: box, position: [4.5, -2.0, 0.55], size: [0.64, 12.44, 1.9]}    # x [4.18, 4.82] y [-8.22, 4.22]
  Maze30: {name: Maze30, type: box, position: [4.65, -11.975, 0.55], size: [0.34, 0.89, 1.9]}    # x [4.48, 4.82] y [-12.42, -11.53]
  Maze31: {name: Maze31, type: box, position: [6.075, -11.925, 0.55], size: [3.19, 0.79, 1.9]}    # x [4.48, 7.67] y [-12.32, -11.53]
  Maze32: {name: Maze32, type: box, position: [8.65, -11.875, 0.55], size: [8.34, 0.69, 1.9]}    # x [4.48, 12.82] y [-12.22, -11.53]
  Maze33: {name: Maze33, type: box, position: [8.475, -10.05, 0.55], size: [0.79, 4.44, 1.9]}    # x [8.08, 8.87] y [-12.27, -7.83]
  Maze34: {name: Maze34, type: box, position: [8.525, 2.075, 0.55], size: [0.69, 12.59, 1.9]}    # x [8.18, 8.87] y [-4.22, 8.37]
  Maze35: {name: Maze35, type: box, position: [12.5, -7.0, 0.55], size: [0.64, 10.44, 1.9]}    # x [12.18, 12.82] y [-12.22, -1.78]
  Maze36: {name: Maze36, type: box, position: [12.55, 0.025, 0.55], size: [0.54, 24.49, 1.9]}    # x [12.28, 12.82] y [-12.22, 12.27]
  Maze37: {name: Maze37, type: box, position: [12.6, 7.125, 0.55], size: [0.64, 10.29, 1.9]}    # x [12.28, 12.92] y [1.98, 12.27]

robots:
  Disks:
    name: MultiRobot
    robots: [R1, R2]
    root: True
  R1:
    name: DiskRobot
    radius: 0.8
    lower_limits: [-12.0, -12.0]
    upper_limits: [12.0, 12.0]
  R2:
    name: DiskRobot
    radius: 0.8
    lower_limits: [-12.0, -12.0]
    upper_limits: [12.0, 12.0]

problem:
  start:
    type: joint
    config: [-11.0, -2.0, 3.0, -11.0]    # R1 in the west wall's opening, R2 at the south gap
  goal:
    type: joint
    config: [3.0, -11.0, -11.0, -2.0]    # exact goal: the two swap places

# No range here: the original's 0.1 made `fibtree solve` 0/4 in 20 s (seeds 1-4, one thread,
# 2026-12-15) where the default (0.2 x the extent, 4.8) solved 4/4 in 0.9-2.5 s with this goal bias.
planner_settings:
  RRT: {goal_bias: 0.1}
  FibrationRrt: {goal_bias: 0.1}
