# A tiny campaign in the authors' benchmark format (fibtree bench --campaign): two entries of
# one group, planners by the authors' names. Scenario files resolve against the folders above.
name: Tiny

scenarios:
  Scenario1:
    name: Crossing
    filename: scenarios/data/disks-in-crossing.yaml
    run_count: 3
    timeout: 20
    planners: [RRT, EST, FibrationRrt]

  Scenario2:
    name: Crossing
    filename: scenarios/data/disks-in-crossing.yaml
    run_count: 2
    timeout: 20
    planners: [DiscreteRRT-0.3]
