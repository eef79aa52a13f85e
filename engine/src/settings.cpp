#include "fibtree/engine/settings.hpp"

#include <array>
#include <utility>

namespace fibtree::engine {
namespace {

// One table per vocabulary: toString, parse and the name lists read the same rows.
constexpr std::array<std::pair<PlannerKind, const char*>, 10> kPlanners{{
    {PlannerKind::FibrationRrt, "fibration-rrt"},
    {PlannerKind::Rrt, "rrt"},
    {PlannerKind::OmplRrt, "ompl-rrt"},
    {PlannerKind::OmplPrrt, "ompl-prrt"},
    {PlannerKind::OmplEst, "ompl-est"},
    {PlannerKind::OmplFmt, "ompl-fmt"},
    {PlannerKind::OmplLbtrrt, "ompl-lbtrrt"},
    {PlannerKind::OmplQrrt, "ompl-qrrt"},
    {PlannerKind::Drrt, "drrt"},
    {PlannerKind::TaskRrt, "task-rrt"},
}};
constexpr std::array<std::pair<TreeChoice, const char*>, 4> kTrees{{
    {TreeChoice::Scenario, "scenario"},
    {TreeChoice::None, "none"},
    {TreeChoice::Decomposition, "decomposition"},
    {TreeChoice::Prioritization, "prioritization"},
}};
constexpr std::array<std::pair<GoalMode, const char*>, 2> kGoalModes{{
    {GoalMode::TopDown, "top-down"},
    {GoalMode::BottomUp, "bottom-up"},
}};
constexpr std::array<std::pair<scheduler::Selector, const char*>, 3> kSelectors{{
    {scheduler::Selector::Exponential, "exponential"},
    {scheduler::Selector::Uniform, "uniform"},
    {scheduler::Selector::LastNode, "last-node"},
}};

template <class Table, class Value>
const char* nameIn(const Table& table, Value value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return "unknown";
}

template <class Table>
auto parseIn(const Table& table, const std::string& name) -> std::optional<typename Table::value_type::first_type> {
  for (const auto& [v, n] : table)
    if (name == n) return v;
  return std::nullopt;
}

}  // namespace

const char* toString(Status status) {
  switch (status) {
    case Status::Exact: return "exact";
    case Status::Approximate: return "approximate";
    case Status::Timeout: return "timeout";
    case Status::Cancelled: return "cancelled";
    case Status::InvalidInput: return "invalid-input";
    case Status::VertexLimit: return "vertex-limit";
    case Status::MemoryLimit: return "memory-limit";
    case Status::InternalError: return "internal-error";
  }
  return "unknown";
}

const char* toString(PlannerKind planner) { return nameIn(kPlanners, planner); }
const char* toString(TreeChoice tree) { return nameIn(kTrees, tree); }
const char* toString(GoalMode mode) { return nameIn(kGoalModes, mode); }
const char* toString(scheduler::Selector selector) { return nameIn(kSelectors, selector); }
const char* toString(SettingSource source) {
  switch (source) {
    case SettingSource::Caller: return "caller";
    case SettingSource::Scenario: return "scenario";
    case SettingSource::Default: break;
  }
  return "default";
}

std::optional<PlannerKind> parsePlanner(const std::string& name) { return parseIn(kPlanners, name); }

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& row : kPlanners) names.emplace_back(row.second);
  return names;
}

std::optional<TreeChoice> parseTreeChoice(const std::string& name) { return parseIn(kTrees, name); }
std::optional<GoalMode> parseGoalMode(const std::string& name) { return parseIn(kGoalModes, name); }

std::optional<scheduler::Selector> parseSelector(const std::string& name) {
  if (name == "last_level") return scheduler::Selector::LastNode;  // the original's spelling
  return parseIn(kSelectors, name);
}

}  // namespace fibtree::engine
