# Found by review: a URDF obstacle naming a device (or FIFO) was read to its end, which /dev/zero
# never reaches (unbounded allocation). Now only regular files of at most 64 MB are read.
obstacles:
  Maze: {type: urdf, filename: /dev/zero}
robots:
  D: {name: DiskRobot, lower_limits: [-5, -5], upper_limits: [5, 5], root: True}
problem:
  start: {config: [0, 0]}
  goal: {config: [1, 1]}
