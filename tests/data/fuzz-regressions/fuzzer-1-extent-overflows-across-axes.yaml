# Found by review: limits of +-1e308 are finite, but their difference is not. The motion-check step
# (0.1 % of the extent) became infinite, so planners and `fibtree check`ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ tested end states only and
# accepted a path straight through the wall. Now: ScenarioError naming upper_limits.
obstacles:
  Wall: {type: box, position: [5, 0, 0], size: [1, 20, 1]}
robots:
  D: {name: DiskRobot, radius: 0.3, lower_limits: [-1e308, -5], upper_limits: [1e304, 5], root: True}
problem:
  start: {config: [-3, 0]}
  goal: {config: [3, 0]}
