# Mobile Navigation: six mobile manipulators (MobileKukaRobot: base x, y, arm-base yaw, seven arm
# joints) cross a 10 x 14 m hall with nine pillars, from the north half to the south half and back,
# arms straight up. Base bounds x in [-5, 5], y in [-7, 7]. The KUKA LWR meshes are approximated by
# cylinders and boxes (robots/kuka_lwr/kuka_endeffector_mobile.urdf). Config blocks of ten
# (x, y, yaw, q1..q7) go to Kuka1..Kuka6. Goal: within 0.5 (sum over the robots).
# Root only; see the -decomposition and -prioritization variants.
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
