# Cube Robots: eight SE(2) boxes, A (1 x 0.5 x 1) to H (4 x 4 x 6), swap sides of a 30 x 30 floor.
# Config triples (x, y, yaw) go to A..H in this order. Goal: L-infinity ball of 0.5. Root only.
name: CubeRobots

obstacles:
  Floor: {type: floor, height: -0.05, width: 30}

robots:
  Team: {name: MultiRobot, robots: [CubeA, CubeB, CubeC, CubeD, CubeE, CubeF, CubeG, CubeH], root: True}
  CubeA: {name: CubeRobot, size: [1, 0.5, 1], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeB: {name: CubeRobot, size: [1, 1, 2], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeC: {name: CubeRobot, size: [1.5, 1, 3], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeD: {name: CubeRobot, size: [2, 1.5, 3], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeE: {name: CubeRobot, size: [2, 3, 4], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeF: {name: CubeRobot, size: [3, 3, 5], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeG: {name: CubeRobot, size: [4, 3, 5], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeH: {name: CubeRobot, size: [4, 4, 6], lower_limits: [-15, -15], upper_limits: [15, 15]}

problem:
  start:
    type: joint
    config: [-10, 5, 0, -10, 0, 0.78, -10, -5, 0, 10, 5, 0, 10, 0, 0.78, 10, -5, 0, 3, -10, 0, -3, -10, 0]
  goal:
    type: joint
    config: [10, 5, 0, 10, 0, 0.78, 10, -5, 0, -10, 5, 0, -10, 0, 0.78, -10, -5, 0, 3, 10, 0, -3, 10, 0]
    threshold: 0.5
