#pragma once
// Fibration trees: nodes are state spaces (each with its robots), edges are fibrations from a
// node (the bundle) to its children (the bases). One child: a sequential fibration (fiber
// bundle: the child drops robots or DoFs); two or more children: a parallel fibration (the node
// is the product of its children). Projections are composed from the spaces' structure: every
// coordinate of every node is tied to a coordinate of the root state, so projecting, inserting
// and sampling the fiber are index maps, whatever the space types. The exception is a partial
// edge (connectPartial): its child's coordinates are a nonlinear function of some of the
// parent's (a PartialMap: forward kinematics down, inverse kinematics up). Such a child and the
// nodes below it stand on the child's own coordinates (its "anchor") instead of the root's.
//
// Threading: immutable after finish(); all const members may be called from any thread.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fibtree/collision/robot.hpp"
#include "fibtree/engine/partial_map.hpp"
#include "fibtree/spaces/rng.hpp"
#include "fibtree/spaces/space.hpp"

namespace fibtree::engine {

enum class FibrationKind {
  None,        ///< a leaf: no fibration below
  Sequential,  ///< one child: fiber bundle A ~ B x F
  Parallel,    ///< several children: A = A1 x ... x AM
  Partial,     ///< one child through a PartialMap (task space): nonlinear project, lifts may fail
};
const char* toString(FibrationKind kind);

/// A bad tree: dimensions that disagree, cycles, a robot in two parallel branches, ...
class TreeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A robot as a node sees it: its model, its own space, and which root coordinates it stands on.
struct NodeRobot {
  std::string name;
  std::shared_ptr<const collision::RobotModel> model;
  spaces::Space space;         ///< group 0
  /// Storage index of each coordinate of `space` in the root state, or, below a partial edge,
  /// in the state of the partial child above it (its anchor).
  std::vector<int> root_axes;
};

struct FibrationNode {
  std::string name;
  std::vector<NodeRobot> robots;
  int parent = -1;
  std::vector<int> children;
  // Derived by FibrationTree::finish():
  spaces::Space space;             ///< product of the robots' spaces, group r = robot r
  std::vector<int> state_offsets;  ///< where robot r starts in the node state
  std::vector<int> root_axes;      ///< anchor storage index of each node coordinate
  std::shared_ptr<const PartialMap> partial;  ///< set when the edge from the parent is partial
  int anchor = 0;                  ///< the root, or the nearest partial child at or above
};

class FibrationTree {
 public:
  /// Adds a node; its robots define its space. Returns its index (the first node is the root).
  int addNode(std::string name, std::vector<NodeRobot> robots);
  /// Declares `child` a base of `parent`; children keep the order of these calls.
  void connect(int parent, int child);
  /// Declares `child` the image of `map` over some of `parent`'s coordinates (a partial edge).
  /// The child's robots index its own state (root_axes 0..n-1 in order).
  void connectPartial(int parent, int child, std::shared_ptr<const PartialMap> map);
  /// Validates and derives the maps. Throws TreeError naming the first problem.
  void finish(spaces::Metric metric);

  int size() const { return static_cast<int>(nodes_.size()); }
  const FibrationNode& node(int i) const { return nodes_.at(i); }
  const std::vector<FibrationNode>& nodes() const { return nodes_; }
  FibrationKind kindBelow(int node) const;
  bool isLeaf(int node) const { return nodes_[node].children.empty(); }
  /// The map of the edge into `child` when it is partial, else null.
  const PartialMap* partialMap(int child) const { return nodes_.at(child).partial.get(); }
  /// True when some child of `node` hangs on a partial edge.
  bool hasPartialChild(int node) const;

  /// Child coordinate i sits at parent coordinate childAxesInParent(child)[i].
  const std::vector<int>& childAxesInParent(int child) const { return child_in_parent_.at(child); }
  /// Parent coordinates that no child covers (the fiber of a sequential fibration).
  const std::vector<int>& fiberAxes(int node) const { return fiber_axes_.at(node); }

  /// Partial edges: false (and NaN coordinates) when the parent state has no image.
  bool project(int child, const double* parent_state, double* child_state) const;
  /// Writes the child's coordinates into a parent state (the insertion map of Alg. 5). Index
  /// edges only: a partial edge lifts through partialMap(child)->lift (throws std::logic_error).
  void insert(int child, const double* child_state, double* parent_state) const;
  /// Projects a root state down to any node (composing the edges); NaN coordinates when a
  /// partial edge on the way has no image.
  std::vector<double> projectFromRoot(int node, const double* root_state) const;

  std::string describe() const;  ///< indented text: kinds, dimensions, robots
  std::string dot() const;       ///< Graphviz DOT

 private:
  std::vector<FibrationNode> nodes_;
  std::vector<std::vector<int>> child_in_parent_;
  std::vector<std::vector<int>> fiber_axes_;
};

}  // namespace fibtree::engine
