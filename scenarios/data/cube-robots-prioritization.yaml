# Cube Robots, prioritization tree, largest first (the instance the paper benchmarks, its
# "PrioritizationLargeToSmall"): the robots are listed H..A, so the first config triple belongs to the
# 4 x 4 x 6 cube H -- a different assignment of starts than cube-robots.yaml. Each sequential
# fibration drops the last cube, down to H alone.
name: CubeRobots

obstacles:
  Floor: {type: floor, height: -0.05, width: 30}

robots:
  Team8: {name: MultiRobot, robots: [Team7, CubeA], root: True}
  Team7: {name: MultiRobot, robots: [Team6, CubeB]}
  Team6: {name: MultiRobot, robots: [Team5, CubeC]}
  Team5: {name: MultiRobot, robots: [Team4, CubeD]}
  Team4: {name: MultiRobot, robots: [Team3, CubeE]}
  Team3: {name: MultiRobot, robots: [Team2, CubeF]}
  Team2: {name: MultiRobot, robots: [CubeH, CubeG]}
  CubeH: {name: CubeRobot, size: [4, 4, 6], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeG: {name: CubeRobot, size: [4, 3, 5], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeF: {name: CubeRobot, size: [3, 3, 5], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeE: {name: CubeRobot, size: [2, 3, 4], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeD: {name: CubeRobot, size: [2, 1.5, 3], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeC: {name: CubeRobot, size: [1.5, 1, 3], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeB: {name: CubeRobot, size: [1, 1, 2], lower_limits: [-15, -15], upper_limits: [15, 15]}
  CubeA: {name: CubeRobot, size: [1, 0.5, 1], lower_limits: [-15, -15], upper_limits: [15, 15]}

projections:
  Drop1:
    name: ProjectionMultiRobot
    parent: Team8
    children: [Team7]
  Drop2:
    name: ProjectionMultiRobot
    parent: Team7
    children: [Team6]
  Drop3:
    name: ProjectionMultiRobot
    parent: Team6
    children: [Team5]
  Drop4:
    name: ProjectionMultiRobot
    parent: Team5
    children: [Team4]
  Drop5:
    name: ProjectionMultiRobot
    parent: Team4
    children: [Team3]
  Drop6:
    name: ProjectionMultiRobot
    parent: Team3
    children: [Team2]
  Drop7:
    name: ProjectionMultiRobot
    parent: Team2
    children: [CubeH]

problem:
  start:
    type: joint
    config: [-10, 5, 0, -10, 0, 0.78, -10, -5, 0, 10, 5, 0, 10, 0, 0.78, 10, -5, 0, 3, -10, 0, -3, -10, 0]
  goal:
    type: joint
    config: [10, 5, 0, 10, 0, 0.78, 10, -5, 0, -10, 5, 0, -10, 0, 0.78, -10, -5, 0, 3, 10, 0, -3, 10, 0]
    threshold: 0.5
