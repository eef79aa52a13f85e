# Cube Robots, decomposition tree: one parallel fibration from the 24-D root onto each cube (SE(2)).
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

projections:
  Decompose:
    name: ProjectionMultiRobot
    parent: Team
    children: [CubeA, CubeB, CubeC, CubeD, CubeE, CubeF, CubeG, CubeH]

problem:
  start:
    type: joint
    config: [-10, 5, 0, -10, 0, 0.78, -10, -5, 0, 10, 5, 0, 10, 0, 0.78, 10, -5, 0, 3, -10, 0, -3, -10, 0]
  goal:
    type: joint
    config: [10, 5, 0, 10, 0, 0.78, 10, -5, 0, -10, 5, 0, -10, 0, 0.78, -10, -5, 0, 3, 10, 0, -3, 10, 0]
    threshold: 0.5
