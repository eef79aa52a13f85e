# Found by review while writing the fuzzer: a projection child whose composite robots name their
# member twice per level made the loader expand 2^40 robot lists (a hang). Now: ScenarioError.
robots:
  Root: {name: MultiRobot, robots: [A], root: True}
  A: {name: DiskRobot, lower_limits: [-5, -5], upper_limits: [5, 5]}
  X0: {name: MultiRobot, robots: [X1, X1]}
  X1: {name: MultiRobot, robots: [X2, X2]}
  X2: {name: MultiRobot, robots: [X3, X3]}
  X3: {name: MultiRobot, robots: [X4, X4]}
  X4: {name: MultiRobot, robots: [X5, X5]}
  X5: {name: MultiRobot, robots: [X6, X6]}
  X6: {name: MultiRobot, robots: [X7, X7]}
  X7: {name: MultiRobot, robots: [X8, X8]}
  X8: {name: MultiRobot, robots: [X9, X9]}
  X9: {name: MultiRobot, robots: [X10, X10]}
  X10: {name: MultiRobot, robots: [X11, X11]}
  X11: {name: MultiRobot, robots: [X12, X12]}
  X12: {name: MultiRobot, robots: [X13, X13]}
  X13: {name: MultiRobot, robots: [X14, X14]}
  X14: {name: MultiRobot, robots: [X15, X15]}
  X15: {name: MultiRobot, robots: [X16, X16]}
  X16: {name: MultiRobot, robots: [X17, X17]}
  X17: {name: MultiRobot, robots: [X18, X18]}
  X18: {name: MultiRobot, robots: [X19, X19]}
  X19: {name: MultiRobot, robots: [X20, X20]}
  X20: {name: MultiRobot, robots: [X21, X21]}
  X21: {name: MultiRobot, robots: [X22, X22]}
  X22: {name: MultiRobot, robots: [X23, X23]}
  X23: {name: MultiRobot, robots: [X24, X24]}
  X24: {name: MultiRobot, robots: [X25, X25]}
  X25: {name: MultiRobot, robots: [X26, X26]}
  X26: {name: MultiRobot, robots: [X27, X27]}
  X27: {name: MultiRobot, robots: [X28, X28]}
  X28: {name: MultiRobot, robots: [X29, X29]}
  X29: {name: MultiRobot, robots: [X30, X30]}
  X30: {name: MultiRobot, robots: [X31, X31]}
  X31: {name: MultiRobot, robots: [X32, X32]}
  X32: {name: MultiRobot, robots: [X33, X33]}
  X33: {name: MultiRobot, robots: [X34, X34]}
  X34: {name: MultiRobot, robots: [X35, X35]}
  X35: {name: MultiRobot, robots: [X36, X36]}
  X36: {name: MultiRobot, robots: [X37, X37]}
  X37: {name: MultiRobot, robots: [X38, X38]}
  X38: {name: MultiRobot, robots: [X39, X39]}
  X39: {name: MultiRobot, robots: [X40, X40]}
  X40: {name: MultiRobot, robots: [A, A]}
projections:
  P: {name: ProjectionMultiRobot, parent: Root, children: [X0]}
problem:
  start: {config: [0, 0]}
  goal: {config: [1, 1]}
