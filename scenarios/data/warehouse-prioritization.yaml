# Warehouse, prioritization tree: a chain of sequential fibrations, each dropping the last vehicle,
# down to Forklift1 alone (priority Forklift1, Forklift2, LiftTruck1, LiftTruck2, LiftTruck3). The
# config order follows the nesting, the same as warehouse.yaml.
name: Warehouse

obstacles:
  # Shelf rows, pallets and the floor plate of a warehouse, as boxes; placed 0.27 m down as in the
  # original (the plate's top then lies at z = -0.258, 1.8 cm under the forklifts' wheels).
  Warehouse: {type: urdf, filename: objects/warehouse.urdf, position: [0, 0, -0.27]}

robots:
  Team5: {name: MultiRobot, robots: [Team4, LiftTruck3], root: True}
  Team4: {name: MultiRobot, robots: [Team3, LiftTruck2]}
  Team3: {name: MultiRobot, robots: [Team2, LiftTruck1]}
  Team2: {name: MultiRobot, robots: [Forklift1, Forklift2]}
  Forklift1: {name: MobileCarForklift, lower_limits: [-3, -7], upper_limits: [3, 7]}
  Forklift2: {name: MobileCarForklift, lower_limits: [-3, -7], upper_limits: [3, 7]}
  LiftTruck1: {name: LiftTruckRobot, lower_limits: [-3, -7], upper_limits: [3, 7]}
  LiftTruck2: {name: LiftTruckRobot, lower_limits: [-3, -7], upper_limits: [3, 7]}
  LiftTruck3: {name: LiftTruckRobot, lower_limits: [-3, -7], upper_limits: [3, 7]}

projections:
  Drop5: {name: ProjectionMultiRobot, parent: Team5, children: [Team4]}
  Drop4: {name: ProjectionMultiRobot, parent: Team4, children: [Team3]}
  Drop3: {name: ProjectionMultiRobot, parent: Team3, children: [Team2]}
  Drop2: {name: ProjectionMultiRobot, parent: Team2, children: [Forklift1]}

problem:
  start:
    type: joint
    config: [1, 0.35, 3.14,
             -0.5, -2, 1.2,
             -2.7, 2, 0,
             -0.8, 4, 0,
             2.9, 3, 0]
  goal:
    type: joint
    config: [-2, -6, 1.57,
             0.7, 5, 1.57,
             -2.7, -6.2, 0,
             2.8, -6.8, 0,
             0, -6, 0]
    threshold: 1
