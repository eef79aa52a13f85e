# Mobile Navigation, decomposition tree: a parallel fibration of the 60-DoF crew onto the six
# robots (10 DoF each), and each robot onto its base disk (MobileKukaBase, R2; yaw and arm dropped by
# Projection_SE2RN_R2). 13 factors. As in the original, the last base (Base6) has bounds
# [-7, 7] x [-7, 7], the others [-5, 5] x [-7, 7]. Problem as in mobile-navigation.yaml.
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
  Crew: {name: MultiRobot, robots: [Kuka1, Kuka2, Kuka3, Kuka4, Kuka5, Kuka6], root: True}
  Kuka1: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka2: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka3: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka4: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka5: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Kuka6: {name: MobileKukaRobot, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base1: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base2: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base3: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base4: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base5: {name: MobileKukaBase, lower_limits: [-5, -7], upper_limits: [5, 7]}
  Base6: {name: MobileKukaBase, lower_limits: [-7, -7], upper_limits: [7, 7]}

projections:
  Split: {name: ProjectionMultiRobot, parent: Crew, children: [Kuka1, Kuka2, Kuka3, Kuka4, Kuka5, Kuka6]}
  Footprint1: {name: Projection_SE2RN_R2, connection: [Kuka1, Base1]}
  Footprint2: {name: Projection_SE2RN_R2, connection: [Kuka2, Base2]}
  Footprint3: {name: Projection_SE2RN_R2, connection: [Kuka3, Base3]}
  Footprint4: {name: Projection_SE2RN_R2, connection: [Kuka4, Base4]}
  Footprint5: {name: Projection_SE2RN_R2, connection: [Kuka5, Base5]}
  Footprint6: {name: Projection_SE2RN_R2, connection: [Kuka6, Base6]}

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
