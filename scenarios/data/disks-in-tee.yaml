# Disks in Tee (paper Fig. "overhead" (c)).
# Two small disks (radius 0.6) sit in a narrow bottom corridor, y in [-5.95, -4.1], which is only
# 1.85 wide: less than two diameters, so they cannot pass each other there. A vertical stem,
# x in [-1.75, 1.75], rises from the corridor's middle. The rear disk (Second) must overtake the
# front one (First), so one of them has to back up into the stem and let the other by.
# Walls are 0.6 m thick and 2.5 m tall; boxes: centre + full size. Root only. Exact goal.
name: DisksInTee
world:
  gravity: [0, 0, 0]

obstacles:
  Floor:         {name: Floor, type: floor, height: -0.15, width: 20.0}
  CorridorFloor: {name: CorridorFloor, type: box, position: [0.0, -6.25, 1.25], size: [23.0, 0.6, 2.5]}
  CeilingWest:   {name: CeilingWest, type: box, position: [-6.8, -3.8, 1.25], size: [9.0, 0.6, 2.5]}
  CeilingEast:   {name: CeilingEast, type: box, position: [6.8, -3.8, 1.25], size: [9.0, 0.6, 2.5]}
  StemWest:      {name: StemWest, type: box, position: [-2.05, 1.9, 1.25], size: [0.6, 12.0, 2.5]}
  StemEast:      {name: StemEast, type: box, position: [2.05, 1.9, 1.25], size: [0.6, 12.0, 2.5]}
  StemCap:       {name: StemCap, type: box, position: [0.0, 7.3, 1.25], size: [5.2, 0.6, 2.5]}
  CorridorWestEnd: {name: CorridorWestEnd, type: box, position: [-11.5, -5.1, 1.25], size: [0.6, 3.5, 2.5]}
  CorridorEastEnd: {name: CorridorEastEnd, type: box, position: [11.5, -5.1, 1.25], size: [0.6, 3.5, 2.5]}

robots:
  Disks:
    name: MultiRobot
    robots: [First, Second]
    root: True
  First:
    name: DiskRobot
    radius: 0.6
    lower_limits: [-10.0, -6.0]
    upper_limits: [10.0, 10.0]
  Second:
    name: DiskRobot
    radius: 0.6
    lower_limits: [-10.0, -6.0]
    upper_limits: [10.0, 10.0]

problem:
  start:
    type: joint
    config: [-3.0, -5.0, -6.0, -5.0]    # both in the west half of the corridor, First ahead (east)
  goal:
    type: joint
    config: [3.0, -5.0, 6.0, -5.0]      # exact goal: east half, Second now ahead of First

planner_settings:
  RRT: {range: 1.0, goal_bias: 0.1}
  FibrationRrt: {range: 1.0, goal_bias: 0.1}
