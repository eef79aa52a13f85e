#include "fibtree/engine/fibration_tree.hpp"

#include <algorithm>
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

FibrationKind FibrationTree::kindBelow(int node) const {
  const auto n = nodes_[node].children.size();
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
  }
  child_in_parent_.assign(size(), {});
  fiber_axes_.assign(size(), {});
  for (int p = 0; p < size(); ++p) {
    const FibrationNode& parent = nodes_[p];
    std::vector<int> covered_by(parent.root_axes.size(), -1);
    for (int c : parent.children) {
      const FibrationNode& child = nodes_[c];
      std::vector<int>& map = child_in_parent_[c];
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
      if (parent.children.size() == 1 && fiber_axes_[p].empty())
        throw TreeError("node " + nodes_[parent.children[0]].name + " equals its parent " + parent.name +
                        ": a sequential fibration must drop robots or DoFs");
    }
  }
}

void FibrationTree::project(int child, const double* parent_state, double* child_state) const {
  const auto& map = child_in_parent_[child];
  for (std::size_t i = 0; i < map.size(); ++i) child_state[i] = parent_state[map[i]];
}

void FibrationTree::insert(int child, const double* child_state, double* parent_state) const {
  const auto& map = child_in_parent_[child];
  for (std::size_t i = 0; i < map.size(); ++i) parent_state[map[i]] = child_state[i];
}

std::vector<double> FibrationTree::projectFromRoot(int node, const double* root_state) const {
  const FibrationNode& n = nodes_[node];
  std::vector<double> out(n.root_axes.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = root_state[n.root_axes[i]];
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
