# Mobile Robot Forest: four mobile manipulators (MobileKukaRobot, arms straight up) in a forest of 21
# pillars 1 m apart swap places diagonally: Kuka1 (-1, -1) <-> Kuka2 (1, 1), Kuka3 (-1, 1) <-> Kuka4
# (1, -1). Base bounds from the URDF: x, y in [-1.5, 1.5]. KUKA meshes approximated as in
# mobile-navigation.yaml. Config blocks of ten go to Kuka1..Kuka4. Goal: within 1.0 (sum).
# Root only; see the -decomposition and -prioritization variants.
name: MobileRobotForest

obstacles:
  Floor: {type: floor, height: -0.255, width: 5}
  # 21 pillars 0.25 x 0.25 x 2 (z in [-0.25, 1.75]) on the integer grid {-2..2}^2 except (+-1, +-1).
  Pillar1: {type: box, position: [-2, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar2: {type: box, position: [-1, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar3: {type: box, position: [0, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar4: {type: box, position: [1, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar5: {type: box, position: [2, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar6: {type: box, position: [-2, 1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar7: {type: box, position: [0, 1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar8: {type: box, position: [2, 1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar9: {type: box, position: [-2, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar10: {type: box, position: [-1, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar11: {type: box, position: [0, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar12: {type: box, position: [1, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar13: {type: box, position: [2, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar14: {type: box, position: [-2, -1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar15: {type: box, position: [0, -1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar16: {type: box, position: [2, -1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar17: {type: box, position: [-2, -2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar18: {type: box, position: [-1, -2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar19: {type: box, position: [0, -2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar20: {type: box, position: [1, -2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar21: {type: box, position: [2, -2, 0.75], size: [0.25, 0.25, 2.0]}

robots:
  Crew: {name: MultiRobot, robots: [Kuka1, Kuka2, Kuka3, Kuka4], root: True}
  Kuka1: {name: MobileKukaRobot}
  Kuka2: {name: MobileKukaRobot}
  Kuka3: {name: MobileKukaRobot}
  Kuka4: {name: MobileKukaRobot}

problem:
  start:
    type: joint
    config: [-1, -1, 0, 0, 0, 0, 0, 0, 0, 0,
             1, 1, 0, 0, 0, 0, 0, 0, 0, 0,
             -1, 1, 0, 0, 0, 0, 0, 0, 0, 0,
             1, -1, 0, 0, 0, 0, 0, 0, 0, 0]
  goal:
    type: joint
    config: [1, 1, 0, 0, 0, 0, 0, 0, 0, 0,
             -1, -1, 0, 0, 0, 0, 0, 0, 0, 0,
             1, -1, 0, 0, 0, 0, 0, 0, 0, 0,
             -1, 1, 0, 0, 0, 0, 0, 0, 0, 0]
    threshold: 1
