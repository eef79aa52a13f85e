# The paper's task-space benchmark (its set 03: four scenarios, 10 runs, Fibration-RRT against
# Task-RRT, limits 720, 7200, 1800 and 1800 s) on fibtree's built-in scenarios, whose meshes are
# covered by primitives. The authors' own files (benchmarks/03 of their data) run the same way
# with --data-dir; their mesh maze makes every state check tens of times dearer.
#   fibtree bench --campaign perf/campaigns/taskspace.yaml --time-scale 0.1 --shard 1/2 --out a
#   fibtree bench --campaign perf/campaigns/taskspace.yaml --time-scale 0.1 --shard 2/2 --out b
#   fibtree graph a b --out merged
name: TaskSpace

scenarios:
  VerticalMaze:
    filename: scenarios/data/vertical-maze.yaml
    run_count: 10
    timeout: 720
    planners: [FibrationRrt, RRTtask]
  FixedOnWall:
    filename: scenarios/data/fixed-on-wall.yaml
    run_count: 10
    timeout: 7200
    planners: [FibrationRrt, RRTtask]
  MobileManipulators:
    filename: scenarios/data/mobile-manipulators.yaml
    run_count: 10
    timeout: 1800
    planners: [FibrationRrt, RRTtask]
  PathVelocityDecomposition:
    filename: scenarios/data/path-velocity-decomposition.yaml
    run_count: 10
    timeout: 1800
    planners: [FibrationRrt, RRTtask]
