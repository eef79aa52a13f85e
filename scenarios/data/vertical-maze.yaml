# Vertical Maze (paper: "Fixed Manipulator", 7 DoF; the authors' 03_taskspace/01_VerticalMaze.yaml).
# A fixed KUKA LWR (KukaRobotTaskSpace, base at the origin) moves its tool point (TCP) through a
# maze standing against a wall: from (0.4, 0.35, 0.95) to (0.4, -0.25, 0.95), goal within 0.025 of
# the TCP target. The root (7 joints) is a partial fibration (ProjectionTaskSpace: forward
# kinematics down, inverse kinematics up) onto the TCP sphere Robot2 (radius 0.01) in the box
# x [0.39, 0.43], y [-0.5, 0.5], z [0, 2].
#
# The original maze is a triangle mesh (objects/maze.urdf: maze.stl scaled 0.15, yaw 1.57, at
# (0.55, 0.1, 0.85); its walls stick out of the wall box to x = 0.383). Below it is a set of boxes
# that COVER the part of the mesh in front of the wall's face (x < 0.425; the rest lies inside the
# wall box), so a path clear of them is clear of the mesh. Made by scripts/vertical-maze-cover.py
# from the reference data (5 mm grid of the mesh's y-z projection, cells merged into rectangles,
# grown by 2 mm); tests/taskspace_test.cpp (VerticalMazeCover) re-checks the cover against the mesh
# when the reference data exists.
name: VerticalMaze

robots:
  Robot1:
    name: KukaRobotTaskSpace
    tcp_lower_limits: [0.39, -0.5, 0]
    tcp_upper_limits: [0.43, 0.5, 2]
    root: True
  Robot2:
    name: SphereRobot
    lower_limits: [0.39, -0.5, 0]
    upper_limits: [0.43, 0.5, 2]
    smooth_path: True

projections:
  Projection1: {name: ProjectionTaskSpace, connection: [Robot1, Robot2]}

obstacles:
  Floor: {name: Floor, type: floor}
  Wall: {name: Box, type: box, position: [0.5, 0.0, 0.75], size: [0.15, 2.0, 1.5]}
# 50 boxes, x [0.380, 0.430], from 7564 marked 5 mm cells
  Maze01: {name: Maze01, type: box, position: [0.4050, -0.2515, 0.3880], size: [0.050, 0.225, 0.010]}  # y [-0.364, -0.139] z [0.383, 0.393]
  Maze02: {name: Maze02, type: box, position: [0.4050, 0.1035, 0.4005], size: [0.050, 0.935, 0.025]}  # y [-0.364, 0.571] z [0.388, 0.413]
  Maze03: {name: Maze03, type: box, position: [0.4050, -0.3490, 0.4830], size: [0.050, 0.030, 0.150]}  # y [-0.364, -0.334] z [0.408, 0.558]
  Maze04: {name: Maze04, type: box, position: [0.4050, 0.1535, 0.4130], size: [0.050, 0.835, 0.010]}  # y [-0.264, 0.571] z [0.408, 0.418]
  Maze05: {name: Maze05, type: box, position: [0.4050, 0.5560, 0.6205], size: [0.050, 0.030, 0.415]}  # y [0.541, 0.571] z [0.413, 0.828]
  Maze06: {name: Maze06, type: box, position: [0.4050, 0.2160, 0.5380], size: [0.050, 0.400, 0.010]}  # y [0.016, 0.416] z [0.533, 0.543]
  Maze07: {name: Maze07, type: box, position: [0.4050, 0.1010, 0.5505], size: [0.050, 0.630, 0.025]}  # y [-0.214, 0.416] z [0.538, 0.563]
  Maze08: {name: Maze08, type: box, position: [0.4050, -0.3465, 0.6030], size: [0.050, 0.035, 0.100]}  # y [-0.364, -0.329] z [0.553, 0.653]
  Maze09: {name: Maze09, type: box, position: [0.4050, -0.0640, 0.5630], size: [0.050, 0.300, 0.010]}  # y [-0.214, 0.086] z [0.558, 0.568]
  Maze10: {name: Maze10, type: box, position: [0.4050, 0.4010, 0.7755], size: [0.050, 0.030, 0.435]}  # y [0.386, 0.416] z [0.558, 0.993]
  Maze11: {name: Maze11, type: box, position: [0.4050, -0.1990, 0.5855], size: [0.050, 0.030, 0.045]}  # y [-0.214, -0.184] z [0.563, 0.608]
  Maze12: {name: Maze12, type: box, position: [0.4050, -0.1965, 0.6205], size: [0.050, 0.035, 0.035]}  # y [-0.214, -0.179] z [0.603, 0.638]
  Maze13: {name: Maze13, type: box, position: [0.4050, -0.1990, 0.6680], size: [0.050, 0.040, 0.070]}  # y [-0.219, -0.179] z [0.633, 0.703]
  Maze14: {name: Maze14, type: box, position: [0.4050, -0.3490, 0.7430], size: [0.050, 0.040, 0.190]}  # y [-0.369, -0.329] z [0.648, 0.838]
  Maze15: {name: Maze15, type: box, position: [0.4050, -0.0340, 0.6880], size: [0.050, 0.040, 0.010]}  # y [-0.054, -0.014] z [0.683, 0.693]
  Maze16: {name: Maze16, type: box, position: [0.4050, 0.0310, 0.7030], size: [0.050, 0.170, 0.030]}  # y [-0.054, 0.116] z [0.688, 0.718]
  Maze17: {name: Maze17, type: box, position: [0.4050, 0.2510, 0.7430], size: [0.050, 0.040, 0.100]}  # y [0.231, 0.271] z [0.693, 0.793]
  Maze18: {name: Maze18, type: box, position: [0.4050, -0.0015, 0.7180], size: [0.050, 0.105, 0.010]}  # y [-0.054, 0.051] z [0.713, 0.723]
  Maze19: {name: Maze19, type: box, position: [0.4050, 0.1010, 0.7355], size: [0.050, 0.030, 0.045]}  # y [0.086, 0.116] z [0.713, 0.758]
  Maze20: {name: Maze20, type: box, position: [0.4050, 0.0985, 0.8705], size: [0.050, 0.035, 0.235]}  # y [0.081, 0.116] z [0.753, 0.988]
  Maze21: {name: Maze21, type: box, position: [0.4050, 0.2535, 0.8405], size: [0.050, 0.035, 0.105]}  # y [0.236, 0.271] z [0.788, 0.893]
  Maze22: {name: Maze22, type: box, position: [0.4050, 0.5535, 0.8455], size: [0.050, 0.035, 0.045]}  # y [0.536, 0.571] z [0.823, 0.868]
  Maze23: {name: Maze23, type: box, position: [0.4050, -0.2265, 0.8330], size: [0.050, 0.055, 0.010]}  # y [-0.254, -0.199] z [0.828, 0.838]
  Maze24: {name: Maze24, type: box, position: [0.4050, -0.2840, 0.8430], size: [0.050, 0.170, 0.020]}  # y [-0.369, -0.199] z [0.833, 0.853]
  Maze25: {name: Maze25, type: box, position: [0.4050, -0.2765, 0.8580], size: [0.050, 0.155, 0.020]}  # y [-0.354, -0.199] z [0.848, 0.868]
  Maze26: {name: Maze26, type: box, position: [0.4050, -0.3190, 0.8680], size: [0.050, 0.060, 0.010]}  # y [-0.349, -0.289] z [0.863, 0.873]
  Maze27: {name: Maze27, type: box, position: [0.4050, 0.5510, 1.0780], size: [0.050, 0.030, 0.430]}  # y [0.536, 0.566] z [0.863, 1.293]
  Maze28: {name: Maze28, type: box, position: [0.4050, 0.2560, 0.9380], size: [0.050, 0.040, 0.100]}  # y [0.236, 0.276] z [0.888, 0.988]
  Maze29: {name: Maze29, type: box, position: [0.4050, 0.0510, 0.9880], size: [0.050, 0.530, 0.010]}  # y [-0.214, 0.316] z [0.983, 0.993]
  Maze30: {name: Maze30, type: box, position: [0.4050, 0.1010, 1.0005], size: [0.050, 0.630, 0.025]}  # y [-0.214, 0.416] z [0.988, 1.013]
  Maze31: {name: Maze31, type: box, position: [0.4050, -0.3490, 1.0030], size: [0.050, 0.040, 0.010]}  # y [-0.369, -0.329] z [0.998, 1.008]
  Maze32: {name: Maze32, type: box, position: [0.4050, -0.3515, 1.1030], size: [0.050, 0.035, 0.200]}  # y [-0.369, -0.334] z [1.003, 1.203]
  Maze33: {name: Maze33, type: box, position: [0.4050, -0.1990, 1.0330], size: [0.050, 0.030, 0.050]}  # y [-0.214, -0.184] z [1.008, 1.058]
  Maze34: {name: Maze34, type: box, position: [0.4050, 0.3260, 1.0130], size: [0.050, 0.180, 0.010]}  # y [0.236, 0.416] z [1.008, 1.018]
  Maze35: {name: Maze35, type: box, position: [0.4050, 0.2635, 1.0180], size: [0.050, 0.055, 0.010]}  # y [0.236, 0.291] z [1.013, 1.023]
  Maze36: {name: Maze36, type: box, position: [0.4050, 0.2510, 1.0805], size: [0.050, 0.030, 0.125]}  # y [0.236, 0.266] z [1.018, 1.143]
  Maze37: {name: Maze37, type: box, position: [0.4050, -0.1965, 1.0705], size: [0.050, 0.035, 0.035]}  # y [-0.214, -0.179] z [1.053, 1.088]
  Maze38: {name: Maze38, type: box, position: [0.4050, -0.1990, 1.1205], size: [0.050, 0.040, 0.075]}  # y [-0.219, -0.179] z [1.083, 1.158]
  Maze39: {name: Maze39, type: box, position: [0.4050, 0.1010, 1.1530], size: [0.050, 0.330, 0.030]}  # y [-0.064, 0.266] z [1.138, 1.168]
  Maze40: {name: Maze40, type: box, position: [0.4050, 0.4010, 1.2205], size: [0.050, 0.040, 0.145]}  # y [0.381, 0.421] z [1.148, 1.293]
  Maze41: {name: Maze41, type: box, position: [0.4050, -0.0490, 1.1730], size: [0.050, 0.030, 0.020]}  # y [-0.064, -0.034] z [1.163, 1.183]
  Maze42: {name: Maze42, type: box, position: [0.4050, -0.0465, 1.2230], size: [0.050, 0.035, 0.090]}  # y [-0.064, -0.029] z [1.178, 1.268]
  Maze43: {name: Maze43, type: box, position: [0.4050, -0.3490, 1.2455], size: [0.050, 0.030, 0.095]}  # y [-0.364, -0.334] z [1.198, 1.293]
  Maze44: {name: Maze44, type: box, position: [0.4050, -0.0490, 1.2755], size: [0.050, 0.040, 0.025]}  # y [-0.069, -0.029] z [1.263, 1.288]
  Maze45: {name: Maze45, type: box, position: [0.4050, -0.0115, 1.2880], size: [0.050, 0.235, 0.010]}  # y [-0.129, 0.106] z [1.283, 1.293]
  Maze46: {name: Maze46, type: box, position: [0.4050, -0.1290, 1.3030], size: [0.050, 0.470, 0.030]}  # y [-0.364, 0.106] z [1.288, 1.318]
  Maze47: {name: Maze47, type: box, position: [0.4050, 0.4060, 1.3030], size: [0.050, 0.320, 0.030]}  # y [0.246, 0.566] z [1.288, 1.318]
  Maze48: {name: Maze48, type: box, position: [0.4050, -0.0290, 1.3180], size: [0.050, 0.270, 0.010]}  # y [-0.164, 0.106] z [1.313, 1.323]
  Maze49: {name: Maze49, type: box, position: [0.4050, 0.3510, 1.3180], size: [0.050, 0.210, 0.010]}  # y [0.246, 0.456] z [1.313, 1.323]
  Maze50: {name: Maze50, type: box, position: [0.4050, 0.2585, 1.3230], size: [0.050, 0.025, 0.010]}  # y [0.246, 0.271] z [1.318, 1.328]

problem:
  start:
    type: task
    Robot2: {config: [0.4, 0.35, 0.95]}
  goal:
    type: task
    threshold: 0.025
    Robot2: {config: [0.4, -0.25, 0.95]}
