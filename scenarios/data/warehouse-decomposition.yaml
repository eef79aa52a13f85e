# Warehouse, decomposition tree: a parallel fibration of the 15-DoF fleet onto the five vehicles
# (3 DoF each). 6 factors. Problem as in warehouse.yaml.
name: Warehouse

obstacles:
  # Shelf rows, pallets and the floor plate of a warehouse, as boxes; placed 0.27 m down as in the
  # original (the plate's top then lies at z = -0.258, 1.8 cm under the forklifts' wheels).
  Warehouse: {type: urdf, filename: objects/warehouse.urdf, position: [0, 0, -0.27]}

robots:
  Fleet: {name: MultiRobot, robots: [Forklift1, Forklift2, LiftTruck1, LiftTruck2, LiftTruck3], root: True}
  Forklift1: {name: MobileCarForklift, lower_limits: [-3, -7], upper_limits: [3, 7]}
  Forklift2: {name: MobileCarForklift, lower_limits: [-3, -7], upper_limits: [3, 7]}
  LiftTruck1: {name: LiftTruckRobot, lower_limits: [-3, -7], upper_limits: [3, 7]}
  LiftTruck2: {name: LiftTruckRobot, lower_limits: [-3, -7], upper_limits: [3, 7]}
  LiftTruck3: {name: LiftTruckRobot, lower_limits: [-3, -7], upper_limits: [3, 7]}

projections:
  Split: {name: ProjectionMultiRobot, parent: Fleet, children: [Forklift1, Forklift2, LiftTruck1, LiftTruck2, LiftTruck3]}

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
