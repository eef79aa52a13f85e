# Multi Disks, prioritization tree: a chain of sequential fibrations, each dropping the last disk,
# down to Disk1 alone (priority Disk1, Disk2, ..., Disk8). Config order follows the nesting.
name: MultiDisks

obstacles:
  Floor: {type: floor, height: -0.15, width: 20}
  Pole: {type: cylinder, position: [0, 0, 2.5], size: [0.5, 5]}

robots:
  Team8: {name: MultiRobot, robots: [Team7, Disk8], root: True}
  Team7: {name: MultiRobot, robots: [Team6, Disk7]}
  Team6: {name: MultiRobot, robots: [Team5, Disk6]}
  Team5: {name: MultiRobot, robots: [Team4, Disk5]}
  Team4: {name: MultiRobot, robots: [Team3, Disk4]}
  Team3: {name: MultiRobot, robots: [Team2, Disk3]}
  Team2: {name: MultiRobot, robots: [Disk1, Disk2]}
  Disk1: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk2: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk3: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk4: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk5: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk6: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk7: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}
  Disk8: {name: DiskRobot, radius: 1.0, height: 0.3, lower_limits: [-10, -10], upper_limits: [10, 10]}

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
    children: [Disk1]

problem:
  start:
    type: joint
    config: [-6, -5, -2, -5, 2, -5, 6, -5, -6, 5, -2, 5, 2, 5, 6, 5]
  goal:
    type: joint
    config: [-6, 5, -2, 5, 2, 5, 6, 5, -6, -5, -2, -5, 2, -5, 6, -5]
    threshold: 0.5
