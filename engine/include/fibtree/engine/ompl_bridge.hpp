#pragma once
// A loaded fibtree Problem seen through OMPL: for running OMPL planners (or OMPL tools) on exactly
// fibtree's space, metric, sampler and collision checking. Include <ompl/base/SpaceInformation.h>
// to use the result; this header only forward-declares it so that including it costs nothing.
//
//   auto si = fibtree::engine::makeOmplSpaceInformation(problem, motion, /*seed=*/7);
//   auto planner = std::make_shared<ompl::geometric::RRTConnect>(si);
#include <cstdint>
#include <memory>

#include "fibtree/collision/checker.hpp"
#include "fibtree/engine/problem.hpp"

namespace ompl::base {
class SpaceInformation;
using SpaceInformationPtr = std::shared_ptr<SpaceInformation>;  // the same alias OMPL declares
}  // namespace ompl::base

namespace fibtree::engine {

/// An OMPL SpaceInformation (already set up) over `problem.space`:
///  - the state space is a RealVectorStateSpace of dimension space.storageSize() (states are flat
///    double arrays in fibtree's storage layout, `->values`) whose distance, interpolate, bounds,
///    maximum extent and equality are fibtree's (rotations included);
///  - each allocated state sampler draws from its own fibtree Rng stream derived from `seed`
///    (never OMPL's global RNG), so runs are reproducible;
///  - validity is `motion->checker().isValid` and motions are `motion->checkMotion`, so the motion
///    resolution is fibtree's, with one CollisionContext per calling thread.
/// `motion` must check states of `problem.space` (same storage size); throws std::invalid_argument if not.
/// Threading: the returned object may be used from several threads at once, like OMPL's own.
ompl::base::SpaceInformationPtr makeOmplSpaceInformation(const Problem& problem,
                                                         std::shared_ptr<const collision::MotionValidator> motion,
                                                         std::uint64_t seed);

}  // namespace fibtree::engine
