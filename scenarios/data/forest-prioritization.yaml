# Mobile Robot Forest, prioritization tree: 8 factors alternating two sequential fibrations, as in the
# original: the last robot is reduced to its base disk (Projection_XSE2RN_XR2), then dropped
# (ProjectionSubspace), down to Kuka1 and its base (Projection_SE2RN_R2). Priority Kuka1, ..., Kuka4;
# the config order follows the nesting (Kuka1 first). The original nests [Rest, R1] so that its first
# config block belongs to its R4; the robots are identical, so this is a relabelling.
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
  Team4: {name: MultiRobot, robots: [Team3, Kuka4], root: True}
  Team4Base: {name: MultiRobot, robots: [Team3, Base4]}
  Team3: {name: MultiRobot, robots: [Team2, Kuka3]}
  Team3Base: {name: MultiRobot, robots: [Team2, Base3]}
  Team2: {name: MultiRobot, robots: [Kuka1, Kuka2]}
  Team2Base: {name: MultiRobot, robots: [Kuka1, Base2]}
  Kuka1: {name: MobileKukaRobot}
  Kuka2: {name: MobileKukaRobot}
  Kuka3: {name: MobileKukaRobot}
  Kuka4: {name: MobileKukaRobot}
  Base1: {name: MobileKukaBase}
  Base2: {name: MobileKukaBase}
  Base3: {name: MobileKukaBase}
  Base4: {name: MobileKukaBase}

projections:
  Reduce4: {name: Projection_XSE2RN_XR2, connection: [Team4, Team4Base]}
  Drop4: {name: ProjectionSubspace, connection: [Team4Base, Team3]}
  Reduce3: {name: Projection_XSE2RN_XR2, connection: [Team3, Team3Base]}
  Drop3: {name: ProjectionSubspace, connection: [Team3Base, Team2]}
  Reduce2: {name: Projection_XSE2RN_XR2, connection: [Team2, Team2Base]}
  Drop2: {name: ProjectionSubspace, connection: [Team2Base, Kuka1]}
  Reduce1: {name: Projection_SE2RN_R2, connection: [Kuka1, Base1]}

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
