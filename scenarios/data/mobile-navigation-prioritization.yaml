# Mobile Navigation, prioritization tree: 12 factors alternating two sequential fibrations, as in the
# original: the last robot is reduced to its base disk (Projection_XSE2RN_XR2), then dropped
# (ProjectionSubspace), down to Kuka1 and its base (Projection_SE2RN_R2). Priority Kuka1, ..., Kuka6;
# the config order follows the nesting (Kuka1 first). The original nests [Rest, A] so that its
# first config block belongs to its last robot F; the robots are identical, so this is a relabelling.
# As in the original, the first robot's base (Base1, its "RobotFi") has bounds [-7, 7] x [-7, 7].
name: MobileNavigation

obstacles:
  Floor: {type: floor, height: -0.25, width: 14}
  # Nine pillars 0.5 x 0.5 x 3 standing on the floor (z in [-0.25, 2.75]).
  Pillar1: {type: box, position: [-5, 0, 1.25], size: [0.5, 0.5, 3.0]}
  Pillar2: {type: box, position: [0, 0, 1.25], size: [0.5, 0.5, 3.0]}
  Pillar3: {type: box, position: [2.5, 0, 1.25], size: [0.5, 0.5, 3.0]}
  Pillar4: {type: box, position: [-5, 2.5, 1.25], size: [0.5, 0.5, 3.0]}
  Pillar5: {type: box, position: [0, 2.5, 1.25], size: [0.5, 0.5, 3.0]}
  Pillar6: {type: box, position: [5, 2.5, 1.25], size: [0.5, 0.5, 3.0]}
  Pillar7: {type: box, position: [-5, -2.5, 1.25], size: [0.5, 0.5, 3.0]}
  Pillar8: {type: box, position: [-2.5, -2.5, 1.25], size: [0.5, 0.5, 3.0]}
  Pillar9: {type: box, position: [2.5, -2.5, 1.25], size: [0.5, 0.5, 3.0]}

robots:
  Team6: {name: MultiRobot, robots: [Team5, Kuka6], root: True}
  Team6Base: {name: MultiRobot, robots: [Team5, Base6]}
  Team5: {name: MultiRobot, robots: [Team4, Kuka5]}
  Team5Base: {name: MultiRobot, robots: [Team4, Base5]}
  Team4: {name: MultiRobot, robots: [Team3, Kuka4]}
  Team4Base: {name: MultiRobot, robots: [Team3, Base4]}
  Team3: {name: MultiRobot, robots: [Team2, Kuka3]}
  Team3Base: {name: MultiRobot, robots: [Team2, Base3]}
  Team2: {name: MultiRobot, robots: [Kuka1, Kuka2]}
  Team2Base: {name: MultiRobot, robots: [Kuka1, Base2]}
  Kuka1: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka2: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka3: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka4: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka5: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka6: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base1: {name: MobileKukaBase, lower_limits: [-7, -7], upper_limits: [7, 7]}
  Base2: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base3: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base4: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base5: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base6: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}

projections:
  Reduce6: {name: Projection_XSE2RN_XR2, connection: [Team6, Team6Base]}
  Drop6: {name: ProjectionSubspace, connection: [Team6Base, Team5]}
  Reduce5: {name: Projection_XSE2RN_XR2, connection: [Team5, Team5Base]}
  Drop5: {name: ProjectionSubspace, connection: [Team5Base, Team4]}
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
    config: [-2.3, 6, 0, 0, 0, 0, 0, 0, 0, 0,
             -0.5, 4, 0, 0, 0, 0, 0, 0, 0, 0,
             2.5, 4, 0, 0, 0, 0, 0, 0, 0, 0,
             0.8, 2, 0, 0, 0, 0, 0, 0, 0, 0,
             1.5, -2, 0, 0, 0, 0, 0, 0, 0, 0,
             -2.2, -1.3, 0, 0, 0, 0, 0, 0, 0, 0]
  goal:
    type: joint
    config: [2, -6, 0, 0, 0, 0, 0, 0, 0, 0,
             1, -6, 0, 0, 0, 0, 0, 0, 0, 0,
             -1, -6, 0, 0, 0, 0, 0, 0, 0, 0,
             -2, -6, 0, 0, 0, 0, 0, 0, 0, 0,
             2, 5.5, 0, 0, 0, 0, 0, 0, 0, 0,
             1, 5.5, 0, 0, 0, 0, 0, 0, 0, 0]
    threshold: 0.5
