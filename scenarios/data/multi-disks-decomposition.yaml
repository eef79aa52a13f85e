# Multi Disks, decomposition tree: one parallel fibration from the 16-D root onto each disk (2-D).
name: MultiDisks

obstacles:
  Floor: {type: floor, height: -0.15, width: 20}
  Pole: {type: cylinder, position: [0, 0, 2.5], size: [0.5, 5]}

robots:
  Team: {name: MultiRobot, robots: [Disk1, Disk2, Disk3, Disk4, Disk5, Disk6, Disk7, Disk8], root: True}
  Disk1: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk2: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk3: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk4: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk5: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk6: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk7: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk8: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}

projections:
  Decompose:
    name: ProjectionMultiRobot
    parent: Team
    children: [Disk1, Disk2, Disk3, Disk4, Disk5, Disk6, Disk7, Disk8]

problem:
  start:
    type: joint
    config: [-6, -5, -2, -5, 2, -5, 6, -5, -6, 5, -2, 5, 2, 5, 6, 5]
  goal:
    type: joint
    config: [-6, 5, -2, 5, 2, 5, 6, 5, -6, -5, -2, -5, 2, -5, 6, -5]
    threshold: 0.5
