#include "fibtree/engine/fibration_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace fibtree::engine {

const char* toString(FibrationKind kind) {
  switch (kind) {
    case FibrationKind::None: return "leaf";
    case FibrationKind::Sequential: return "sequential";
    case FibrationKind::Parallel: return "parallel";
    case FibrationKind::Partial: return "partial";
  }
  return "unknown";
}

int FibrationTree::addNode(std::string name, std::vector<NodeRobot> robots) {
  if (robots.empty()) throw TreeError("tree node " + name + " has no robots");
  FibrationNode n;
  n.name = std::move(name);
  n.robots = std::move(robots);
  nodes_.push_back(std::move(n));
  return size() - 1;
}

void FibrationTree::connect(int parent, int child) {
  if (parent < 0 || parent >= size() || child < 0 || child >= size())
    throw TreeError("tree edge between unknown nodes");
  if (parent == child) throw TreeError("node " + nodes_[child].name + " projects onto itself");
  if (nodes_[child].parent != -1)
    throw TreeError("node " + nodes_[child].name + " has two parents (" + nodes_[nodes_[child].parent].name + " and " +
                    nodes_[parent].name + ")");
  nodes_[child].parent = parent;
  nodes_[parent].children.push_back(child);
}

void FibrationTree::connectPartial(int parent, int child, std::shared_ptr<const PartialMap> map) {
  if (!map) throw TreeError("partial edge without a map");
  connect(parent, child);
  nodes_[child].partial = std::move(map);
}

bool FibrationTree::hasPartialChild(int node) const {
  for (int c : nodes_[node].children)
    if (nodes_[c].partial) return true;
  return false;
}

FibrationKind FibrationTree::kindBelow(int node) const {
  const auto n = nodes_[node].children.size();
  if (n == 1 && nodes_[nodes_[node].children[0]].partial) return FibrationKind::Partial;
  return n == 0 ? FibrationKind::None : n == 1 ? FibrationKind::Sequential : FibrationKind::Parallel;
}

void FibrationTree::finish(spaces::Metric metric) {
  if (nodes_.empty()) throw TreeError("the tree has no nodes");
  if (nodes_[0].parent != -1) throw TreeError("the root node " + nodes_[0].name + " has a parent (a cycle)");
  // Every node must reach the root without revisiting a node.
  for (int i = 0; i < size(); ++i) {
    std::set<int> seen;
    for (int k = i; k != 0; k = nodes_[k].parent) {
      if (k == -1) throw TreeError("node " + nodes_[i].name + " does not reach the root " + nodes_[0].name);
      if (!seen.insert(k).second) throw TreeError("the projections through " + nodes_[k].name + " form a cycle");
    }
  }
  // Anchors top-down: a node's parent comes before it on every root path.
  std::vector<int> order{0};
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int c : nodes_[order[k]].children) order.push_back(c);
  for (int i : order) nodes_[i].anchor = i == 0 || nodes_[i].partial ? i : nodes_[nodes_[i].parent].anchor;
  for (FibrationNode& n : nodes_) {
    n.space = spaces::Space();
    n.state_offsets.clear();
    n.root_axes.clear();
    std::set<int> used;
    for (std::size_t r = 0; r < n.robots.size(); ++r) {
      const NodeRobot& robot = n.robots[r];
      if (static_cast<int>(robot.root_axes.size()) != robot.space.storageSize())
        throw TreeError("robot " + robot.name + " in node " + n.name + " has " + std::to_string(robot.root_axes.size()) +
                        " root axes for a state of " + std::to_string(robot.space.storageSize()));
      n.state_offsets.push_back(n.space.storageSize());
      n.space.append(robot.space, static_cast<int>(r));
      for (int a : robot.root_axes) {
        if (!used.insert(a).second) throw TreeError("robot " + robot.name + " appears twice in node " + n.name);
        n.root_axes.push_back(a);
      }
    }
    n.space.setMetric(metric);
    if (n.partial) {
      if (n.partial->childSize() != n.space.storageSize())
        throw TreeError("the partial edge onto " + n.name + " (" + n.partial->describe() + ") has " +
                        std::to_string(n.partial->childSize()) + " coordinates, the node " +
                        std::to_string(n.space.storageSize()));
      for (int k = 0; k < n.space.storageSize(); ++k)
        if (n.root_axes[static_cast<std::size_t>(k)] != k)
          throw TreeError("the robots of " + n.name + " must index its own state in order (it is a partial child)");
    }
  }
  child_in_parent_.assign(size(), {});
  fiber_axes_.assign(size(), {});
  for (int p = 0; p < size(); ++p) {
    const FibrationNode& parent = nodes_[p];
    std::vector<int> covered_by(parent.root_axes.size(), -1);
    for (int c : parent.children) {
      const FibrationNode& child = nodes_[c];
      std::vector<int>& map = child_in_parent_[c];
      if (child.partial) {
        for (int at : child.partial->parentAxes()) {
          if (at < 0 || at >= static_cast<int>(covered_by.size()))
            throw TreeError("the partial edge onto " + child.name + " reads coordinates " + parent.name + " does not have");
          if (covered_by[at] != -1)
            throw TreeError("nodes " + nodes_[covered_by[at]].name + " and " + child.name + " share a robot below " +
                            parent.name);
          covered_by[at] = c;
        }
        continue;
      }
      for (int a : child.root_axes) {
        const auto it = std::find(parent.root_axes.begin(), parent.root_axes.end(), a);
        if (it == parent.root_axes.end())
          throw TreeError("node " + child.name + " is not a base of " + parent.name +
                          ": it has coordinates its parent does not (incompatible spaces)");
        const int at = static_cast<int>(it - parent.root_axes.begin());
        if (covered_by[at] != -1)
          throw TreeError("nodes " + nodes_[covered_by[at]].name + " and " + child.name +
                          " share a robot in the parallel fibration of " + parent.name);
        covered_by[at] = c;
        map.push_back(at);
      }
    }
    if (!parent.children.empty()) {
      for (std::size_t i = 0; i < covered_by.size(); ++i)
        if (covered_by[i] == -1) fiber_axes_[p].push_back(static_cast<int>(i));
      if (parent.children.size() >= 2 && !fiber_axes_[p].empty())
        throw TreeError("the children of " + parent.name + " do not cover all of its robots (a parallel fibration is a product)");
      if (parent.children.size() == 1 && fiber_axes_[p].empty() && !nodes_[parent.children[0]].partial)
        throw TreeError("node " + nodes_[parent.children[0]].name + " equals its parent " + parent.name +
                        ": a sequential fibration must drop robots or DoFs");
    }
  }
}

bool FibrationTree::project(int child, const double* parent_state, double* child_state) const {
  if (const PartialMap* partial = nodes_[child].partial.get()) {
    if (partial->project(parent_state, child_state)) return true;
    std::fill(child_state, child_state + partial->childSize(), std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  const auto& map = child_in_parent_[child];
  for (std::size_t i = 0; i < map.size(); ++i) child_state[i] = parent_state[map[i]];
  return true;
}

void FibrationTree::insert(int child, const double* child_state, double* parent_state) const {
  if (nodes_[child].partial)
    throw std::logic_error("node " + nodes_[child].name + " hangs on a partial edge: lift it through its map");
  const auto& map = child_in_parent_[child];
  for (std::size_t i = 0; i < map.size(); ++i) parent_state[map[i]] = child_state[i];
}

std::vector<double> FibrationTree::projectFromRoot(int node, const double* root_state) const {
  const FibrationNode& n = nodes_[node];
  std::vector<double> out(n.root_axes.size());
  if (n.anchor == 0) {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = root_state[n.root_axes[i]];
    return out;
  }
  // Below a partial edge: the anchor's state through its parent, then the index map.
  const FibrationNode& anchor = nodes_[n.anchor];
  const std::vector<double> above = projectFromRoot(anchor.parent, root_state);
  std::vector<double> anchored(static_cast<std::size_t>(anchor.space.storageSize()));
  project(n.anchor, above.data(), anchored.data());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = anchored[static_cast<std::size_t>(n.root_axes[i])];
  return out;
}

std::string FibrationTree::describe() const {
  std::ostringstream out;
  auto visit = [&](auto&& self, int i, int depth) -> void {
    const FibrationNode& n = nodes_[i];
    out << std::string(2 * depth, ' ') << n.name << "  dim " << n.space.dof() << "  " << n.space.describe() << "  robots [";
    for (std::size_t r = 0; r < n.robots.size(); ++r) out << (r ? ", " : "") << n.robots[r].name;
    out << "]";
    if (!n.children.empty()) out << "  -> " << toString(kindBelow(i)) << " fibration";
    if (n.partial) out << "  (" << n.partial->describe() << ")";
    out << "\n";
    for (int c : n.children) self(self, c, depth + 1);
  };
  visit(visit, 0, 0);
  return out.str();
}

std::string FibrationTree::dot() const {
  std::ostringstream out;
  out << "digraph fibration_tree {\n  node [shape=box];\n";
  for (int i = 0; i < size(); ++i) {
    const FibrationNode& n = nodes_[i];
    out << "  n" << i << " [label=\"" << n.name << "\\ndim " << n.space.dof() << "\\n";
    for (std::size_t r = 0; r < n.robots.size(); ++r) out << (r ? ", " : "") << n.robots[r].name;
    out << "\"];\n";
  }
  for (int i = 0; i < size(); ++i)
    for (int c : nodes_[i].children)
      out << "  n" << i << " -> n" << c << " [label=\"" << toString(kindBelow(i)) << "\"];\n";
  out << "}\n";
  return out.str();
}

}  // namespace fibtree::engine
