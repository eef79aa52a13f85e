#pragma once
// State spaces as values: products of bounded R^n, SO(2), SO(3) and Reeds-Shepp car components.
//
// A state is a flat array of `storageSize()` doubles owned by the caller; no space allocates per state.
// Threading: a Space is immutable after it is built; every const member may be called from any thread.
// Reeds-Shepp components share one immutable OMPL solver between copies (const calls, no state).
//
// Contract (tests/space_conformance_test.cpp checks it for every space):
//   distance(q, q) == 0, distance(a, b) == distance(b, a), triangle inequality,
//   interpolate(a, b, 0) == a, interpolate(a, b, 1) == b (up to angle normalisation),
//   sampleUniform lands inside the bounds, enforceBounds(q) makes satisfiesBounds(q) true.
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <span>
#include <string>
#include <vector>

#include "fibtree/spaces/rng.hpp"

namespace fibtree::spaces {

namespace detail {
class ReedsSheppCurves;  // spaces/src/reeds_shepp.hpp; keeps OMPL out of this header
struct Curve;
}
class Geodesic;

/// Which metric a space measures with. L-infinity is the paper's: the largest displacement of any
/// DoF of any robot, a rotation counting by its angle. L2 combines the same per-DoF terms by sqrt of sum.
enum class Metric { LInfinity, L2 };

enum class ComponentKind {
  Real,  ///< bounded R^n, storage n
  SO2,   ///< planar rotation, one angle in [-pi, pi], storage 1
  SO3,   ///< spatial rotation, unit quaternion (w, x, y, z), storage 4, DoF 3
  ReedsShepp,  ///< a car (x, y, yaw) whose distance and geodesics are Reeds-Shepp curves, storage 3
};

struct Component {
  ComponentKind kind = ComponentKind::Real;
  int offset = 0;   ///< first storage index
  int size = 0;     ///< storage length
  int dof = 0;      ///< degrees of freedom
  int group = 0;    ///< which robot (or other user-defined block) owns the component
  /// A time coordinate (a bounded R^1 in [0, max_time] tagged as time, see Space::addTime): it
  /// only moves forward, and its group's other coordinates move at most max_velocity per second.
  bool time = false;
  double max_velocity = 0.0;  ///< time components only
};

/// Thrown for contract violations when building or using a space (bad bounds, wrong lengths).
class SpaceError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Space {
 public:
  Space() = default;

  // ---- building -------------------------------------------------------------------------------
  /// Appends a bounded R^n component; lower[i] <= upper[i], all finite.
  Space& addReal(std::span<const double> lower, std::span<const double> upper, int group = 0);
  Space& addSO2(int group = 0);
  Space& addSO3(int group = 0);
  /// Appends a Reeds-Shepp car: (x, y) bounded, yaw in [-pi, pi], curves of `turning_radius`.
  Space& addReedsShepp(std::span<const double> lower_xy, std::span<const double> upper_xy, double turning_radius,
                       int group = 0);
  /// Appends a time coordinate in [0, max_time] for `group`: states of the group are reachable
  /// from each other only forwards in time and at most `max_velocity` fast (configDistance per
  /// second). Storage 1, a Real axis for metric, sampling and interpolation. One per group.
  Space& addTime(double max_time, double max_velocity, int group = 0);
  /// Appends all components of `other`, shifting its groups by `group_offset`.
  Space& append(const Space& other, int group_offset = 0);
  Space& setMetric(Metric metric);

  static Space realVector(std::span<const double> lower, std::span<const double> upper);
  static Space se2(std::span<const double> lower_xy, std::span<const double> upper_xy);
  static Space se3(std::span<const double> lower_xyz, std::span<const double> upper_xyz);

  // ---- shape ----------------------------------------------------------------------------------
  int dof() const { return dof_; }
  int storageSize() const { return storage_; }
  Metric metric() const { return metric_; }
  const std::vector<Component>& components() const { return components_; }
  int groupCount() const { return group_count_; }
  /// Storage indices of Real components and of cars' (x, y): the axes on which box bounds are valid
  /// lower bounds (a car's curve is at least as long as the straight line between its positions).
  const std::vector<int>& euclideanAxes() const { return euclidean_axes_; }
  /// Lower/upper bound of storage axis i (Real axes only; angles report [-pi, pi], quaternions [-1, 1]).
  double lowerBound(int axis) const { return lower_[axis]; }
  double upperBound(int axis) const { return upper_[axis]; }

  // ---- time -----------------------------------------------------------------------------------
  /// True when some group has a time coordinate.
  bool isTimed() const { return timed_; }
  /// Storage index of `group`'s time coordinate, -1 when it has none.
  int timeAxis(int group) const;
  /// The speed limit of `group` (0 when it has no time coordinate).
  double maxVelocity(int group) const;
  /// Euclidean displacement of `group`'s coordinates other than time (angles by their wrapped
  /// difference, rotations by angle): the distance the speed limit applies to.
  double configDistance(const double* a, const double* b, int group) const;
  /// True when every timed group gets from a to b forwards in time within its speed limit
  /// (configDistance <= max_velocity * dt, with a relative slack of 1e-9; dt = 0 only standing still).
  bool reachableInTime(const double* a, const double* b) const;

  // ---- metric ---------------------------------------------------------------------------------
  double distance(const double* a, const double* b) const;
  /// distance(a, b), bit for bit, when it is at most `bound`; otherwise some value above `bound`.
  /// For nearest-neighbour scans: a car's curve is solved only when its chord and its turn (a lower
  /// bound of the curve's length) leave it a chance of being within the bound.
  double distanceWithin(const double* a, const double* b, double bound) const;
  /// The largest distance between two states of the space under its metric.
  double maxExtent() const { return max_extent_; }
  /// Per-group Euclidean displacement (rotations by angle, cars by curve length, over the turning
  /// radius if that is below 1): out[g] for g < groupCount(). No body point of a group moves more
  /// than (1 + its distance from the group's origin) x this.
  void groupDisplacement(const double* a, const double* b, double* out) const;
  /// Largest extent of each group's own subspace (diagonal of its box, pi per rotation; a car adds
  /// pi x its turning radius to its box diagonal).
  const std::vector<double>& groupExtents() const { return group_extent_; }

  // ---- geometry -------------------------------------------------------------------------------
  /// out = geodesic point at fraction t in [0, 1] from a to b; out may alias a or b.
  void interpolate(const double* a, const double* b, double t, double* out) const;
  void sampleUniform(Rng& rng, double* out) const;
  /// Uniform in the box of half-width `radius` around `center` (per DoF), clipped to the bounds.
  void sampleUniformNear(Rng& rng, const double* center, double radius, double* out) const;
  bool satisfiesBounds(const double* q) const;
  void enforceBounds(double* q) const;
  bool isFinite(const double* q) const;

  // ---- user-facing configurations ---------------------------------------------------------------
  /// A configuration has dof() numbers: SO3 is (yaw, pitch, roll), quaternion = Rz(yaw)Ry(pitch)Rx(roll).
  void fromConfig(std::span<const double> config, double* out) const;
  void toConfig(const double* q, double* out) const;
  std::vector<double> fromConfig(std::span<const double> config) const;
  std::vector<double> toConfig(const double* q) const;

  std::string describe() const;

 private:
  friend class Geodesic;
  void finish();
  /// interpolate() and groupDisplacement() with each car's curve given (null: solved here).
  void interpolateAlong(const double* a, const double* b, double t, const detail::Curve* curves, double* out) const;
  void groupDisplacementAlong(const double* a, const double* b, const detail::Curve* curves, double* out) const;

  std::vector<Component> components_;
  /// Parallel to components_: the curves of a ReedsShepp component, null for the others.
  std::vector<std::shared_ptr<const detail::ReedsSheppCurves>> curves_;
  std::vector<double> lower_, upper_;
  std::vector<int> euclidean_axes_;
  std::vector<double> group_extent_;
  Metric metric_ = Metric::LInfinity;
  int dof_ = 0;
  int storage_ = 0;
  int group_count_ = 0;
  bool all_real_ = true;
  bool has_curves_ = false;  ///< some component is a Reeds-Shepp car
  bool timed_ = false;
  double max_extent_ = 0.0;
};

/// One segment's geodesic, with every car's Reeds-Shepp curve solved once: point(t) equals
/// space.interpolate(a, b, t) bit for bit, and groupDisplacement() space.groupDisplacement(a, b),
/// without solving the curves again (a motion check takes tens of points along one segment, and
/// each solve is some 50 candidate words of trigonometry per car). For spaces without cars it is
/// interpolate() itself.
/// Threading: a value owned by one thread at a time; reset() reuses its storage. The space must
/// outlive the use between reset() and the last point().
class Geodesic {
 public:
  Geodesic();
  Geodesic(const Space& space, const double* a, const double* b);
  Geodesic(const Geodesic&);
  Geodesic(Geodesic&&) noexcept;
  Geodesic& operator=(const Geodesic&);
  Geodesic& operator=(Geodesic&&) noexcept;
  ~Geodesic();

  /// The segment from a to b (copied: later writes to a or b do not change it).
  void reset(const Space& space, const double* a, const double* b);
  /// The point at fraction t in [0, 1]; out may be any buffer of the space's storage size.
  void point(double t, double* out) const;
  /// Per-group displacement of the segment, as Space::groupDisplacement.
  void groupDisplacement(double* out) const;

 private:
  const Space* space_ = nullptr;
  std::vector<double> a_, b_;
  std::vector<detail::Curve> curves_;  ///< one per car component, in component order
};

/// Wraps an angle into [-pi, pi).
double wrapAngle(double angle);

}  // namespace fibtree::spaces
