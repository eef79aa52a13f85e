# Mobile Robot Forest, decomposition tree: a parallel fibration of the 40-DoF crew onto the four
# robots (10 DoF each), and each robot onto its base disk (MobileKukaBase, R2, bounds from the URDF
# +-1.5) via Projection_SE2RN_R2. 9 factors. Problem as in forest.yaml.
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
  Base1: {name: MobileKukaBase}
  Base2: {name: MobileKukaBase}
  Base3: {name: MobileKukaBase}
  Base4: {name: MobileKukaBase}

projections:
  Split: {name: ProjectionMultiRobot, parent: Crew, children: [Kuka1, Kuka2, Kuka3, Kuka4]}
  Footprint1: {name: Projection_SE2RN_R2, connection: [Kuka1, Base1]}
  Footprint2: {name: Projection_SE2RN_R2, connection: [Kuka2, Base2]}
  Footprint3: {name: Projection_SE2RN_R2, connection: [Kuka3, Base3]}
  Footprint4: {name: Projection_SE2RN_R2, connection: [Kuka4, Base4]}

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
