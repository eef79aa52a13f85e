# Warehouse: two forklifts (MobileCarForklift) and three lift trucks (LiftTruckRobot), all holonomic
# on SE(2) (x, y, yaw), swap ends of a warehouse with shelf rows along the walls, two centre shelves and
# six pallets. Bounds x in [-3, 3], y in [-7, 7]. Starts F1 (1, 0.35, 3.14), F2 (-0.5, -2, 1.2),
# L1 (-2.7, 2), L2 (-0.8, 4), L3 (2.9, 3); goals F1 (-2, -6, 1.57), F2 (0.7, 5, 1.57), L1 (-2.7, -6.2),
# L2 (2.8, -6.8), L3 (0, -6). The warehouse (objects/warehouse.urdf, 16 boxes: shelf blocks filled
# solid), forklift (15 boxes) and lift truck (8 boxes) approximate the original meshes. Config triples
# go to Forklift1, Forklift2, LiftTruck1..3. Goal: within 1.0 (sum of SE(2) distances).
# Root only; see the -decomposition and -prioritization variants.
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
