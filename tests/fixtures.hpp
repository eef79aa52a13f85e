#pragma once
// Scenario texts several test files share.
#include <string>

namespace fibtree::testing {

// Four boxes walling in [1.5, 4.5] x [-1.3, 1.3] (inner faces) in a [-5, 5]^2 world: a disk
// outside can never reach a goal inside, so only a stop (time limit, cancel, bound) ends a solve.
inline const std::string kCageWalls = R"(obstacles:
  N: {type: box, position: [3, 1.5, 0], size: [3, 0.4, 1]}
  S: {type: box, position: [3, -1.5, 0], size: [3, 0.4, 1]}
  E: {type: box, position: [4.7, 0, 0], size: [0.4, 3.4, 1]}
  W: {type: box, position: [1.3, 0, 0], size: [0.4, 3.4, 1]}
)";

/// One disk at (-3, 0), its goal (3, 0) in the cage.
inline const std::string kWalledInDisk = "name: WalledIn\n" + kCageWalls + R"(robots:
  D: {name: DiskRobot, radius: 0.3, lower_limits: [-5, -5], upper_limits: [5, 5], root: True}
problem:
  start: {type: joint, config: [-3, 0]}
  goal: {type: joint, config: [3, 0]}
)";

/// Two disks; A's goal (3, 0) is in the cage, B's (3, 3) is free.
inline const std::string kWalledInPair = "name: WalledInPair\n" + kCageWalls + R"(robots:
  Pair: {name: MultiRobot, robots: [A, B], root: True}
  A: {name: DiskRobot, radius: 0.3, lower_limits: [-5, -5], upper_limits: [5, 5]}
  B: {name: DiskRobot, radius: 0.3, lower_limits: [-5, -5], upper_limits: [5, 5]}
problem:
  start: {type: joint, config: [-3, 0, -3, 3]}
  goal: {type: joint, config: [3, 0, 3, 3]}
)";

// Two disks (radius 0.5) swap columns around a unit box at the origin; bounds [-5, 5]^2. The CLI
// tests break or check one piece of it at a time.
inline const std::string kTwoDiskProbe = R"(name: Probe
obstacles:
  Wall: {type: box, position: [0, 0, 0], size: [1, 1, 1]}
robots:
  Pair: {name: MultiRobot, robots: [A, B], root: True}
  A: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
  B: {name: DiskRobot, radius: 0.5, lower_limits: [-5, -5], upper_limits: [5, 5]}
problem:
  start: {type: joint, config: [-3, -3, 3, 3]}
  goal: {type: joint, config: [3, -3, -3, 3]}
)";

}  // namespace fibtree::testing
