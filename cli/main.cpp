// fibtree: the command-line front end (solve, list, tree, check, render, view, bench).
// Exit codes: 0 solved / valid, 1 not solved / invalid path, 2 bad input.
#include <CLI/CLI.hpp>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <time.h>
#include <unistd.h>

#include "bench.hpp"
#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"
#include "output_error.hpp"
#include "report.hpp"
#include "svg.hpp"
#include "view.hpp"

namespace {

using namespace fibtree;
constexpr int kExitBadInput = 2;
constexpr int kExitInternalError = 3;
using Clock = std::chrono::steady_clock;

int badInput(const std::string& message) {
  std::cerr << "fibtree: " << message << "\n";
  return kExitBadInput;
}

// A failure that is fibtree's fault, not the input's: its own exit code, so scripts can tell.
int internalError(const std::string& message) {
  std::cerr << "fibtree: internal error: " << message << "\n";
  return kExitInternalError;
}

engine::Problem loadScenario(const std::string& name, const std::string& data_dir) {
  scenarios::LoadOptions options;
  options.data_dir = data_dir;
  return scenarios::loadFile(scenarios::resolve(name), options);
}

// The cores this process may run on (its affinity mask, as taskset or a container sets it).
int coresAvailable() {
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof(mask), &mask) == 0) return std::max(1, CPU_COUNT(&mask));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

struct SolveOptions {
  std::string scenario;
  std::string planner = "fibration-rrt";
  double time_limit_s = 10.0;
  std::uint64_t seed = 0;
  int threads = coresAvailable();
  std::string output, svg, data_dir;
  std::optional<double> range, goal_bias;
  std::string tree = "scenario";
  std::optional<std::string> goal_mode, selector;  ///< unset: the scenario's, else the default
  bool no_section_search = false;
  bool deterministic = false;
  std::optional<std::size_t> max_vertices;
  std::optional<double> max_memory_mb;
  std::size_t save_trees = 0;
  bool quiet = false;
  double drrt_roadmap_time_s = 1.0;
  // Issue 13: tracing, the paper's mode, shortcutting.
  std::string trace;
  bool paper_defaults = false;
  bool no_simplify = false;
  std::optional<double> simplify_time_s;
  // Each tail remedy alone (for measuring them one by one).
  bool no_alternative_paths = false, no_child_shortcuts = false;
  std::optional<double> block_moves;
  std::optional<std::uint64_t> restart_unit;
  std::optional<std::uint64_t> fallback_after;
  std::optional<std::uint64_t> fallback_stall;
  bool unbudgeted_sections = false;  // issue 13, drones-in-pipe
  std::optional<double> fiber_rest_bias;
  bool no_prioritized_sections = false;  // issue 13, drones-in-pipe-prioritization
  std::optional<std::uint64_t> prioritized_section_iterations;
  // Issue 11, task space.
  bool joint_nearest = false;
  std::string task_rrt_mode = "fair";
  // Issue 11, time.
  bool untimed_nearest = false, no_time_branches = false;
  bool no_time_route_novelty = false, no_time_shortcut_published = false;  // route novelty below a time fiber
  bool no_time_route_walls = false, no_time_child_margins = false;
  double tcp_box_samples = 0.0, arm_root_share = 4.0;  // whole-root task-space samples, the root's share
  double unsolved_share = 16.0;                        // the frontier's selection weight factor
  double goal_posture_share = 4.0;                     // goal-posture schedules' share of the root's work
};

// When the process was started, from /proc/self/stat (field 22, clock ticks after boot), so that
// --time-limit also covers exec and the dynamic loading before main() (tens of ms with OMPL,
// assimp, TBB). Resolution one tick (10 ms); `now` where /proc is missing or disagrees.
Clock::time_point processStart(Clock::time_point now) {
  std::ifstream in("/proc/self/stat");
  std::string stat;
  std::getline(in, stat);
  const auto name_end = stat.rfind(')');  // the command name may hold spaces
  timespec boot{};
  if (name_end == std::string::npos || clock_gettime(CLOCK_BOOTTIME, &boot) != 0) return now;
  std::istringstream fields(stat.substr(name_end + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i < 22) continue;
    const double started_s = std::strtod(field.c_str(), nullptr) / static_cast<double>(sysconf(_SC_CLK_TCK));
    const double age_s = static_cast<double>(boot.tv_sec) + 1e-9 * static_cast<double>(boot.tv_nsec) - started_s;
    if (age_s >= 0.0 && age_s < 10.0)
      return now - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(age_s));
  }
  return now;
}

// Share of --time-limit kept back for writing the result (JSON, SVG): a few ms in practice.
constexpr double kOutputShare = 0.02;

// Fills the Fibration-RRT choices of `settings` from the options; returns an error or "".
std::string applyTreeOptions(const SolveOptions& o, engine::PlannerSettings& settings) {
  const auto t = engine::parseTreeChoice(o.tree);
  if (!t) return "--tree: unknown tree '" + o.tree + "' (scenario, none, decomposition, prioritization)";
  settings.tree = *t;
  if (o.goal_mode) {
    settings.goal_mode = engine::parseGoalMode(*o.goal_mode);
    if (!settings.goal_mode) return "--goal-mode: unknown goal mode '" + *o.goal_mode + "' (top-down, bottom-up)";
  }
  if (o.selector) {
    settings.selector = engine::parseSelector(*o.selector);
    if (!settings.selector) return "--selector: unknown selector '" + *o.selector + "' (exponential, uniform, last-node)";
  }
  if (o.no_section_search) settings.section_search = false;
  return {};
}

// Where a setting came from, as the solve's text output says it.
const char* settingSource(engine::SettingSource source) {
  switch (source) {
    case engine::SettingSource::Caller: return "the command line";
    case engine::SettingSource::Scenario: return "the scenario file";
    case engine::SettingSource::Default: break;
  }
  return "the default";
}

// `call_start`: when the process began. --time-limit covers the whole call: loading, solving, output.
int runSolve(const SolveOptions& o, Clock::time_point call_start) {
  const auto planner = engine::parsePlanner(o.planner);
  if (!planner) return badInput("--planner: unknown planner '" + o.planner + "'");
  const engine::Problem problem = loadScenario(o.scenario, o.data_dir);
  engine::PlannerSettings settings;
  settings.planner = *planner;
  settings.time_limit_s = o.time_limit_s;
  settings.seed = o.seed;
  settings.threads = o.threads;
  settings.range = o.range;
  settings.goal_bias = o.goal_bias;
  settings.deterministic = o.deterministic;
  settings.drrt_roadmap_time_s = o.drrt_roadmap_time_s;
  if (o.max_vertices) settings.max_vertices = *o.max_vertices;
  settings.max_memory_mb = o.max_memory_mb;
  settings.keep_search_tree_vertices = o.save_trees;
  if (const std::string error = applyTreeOptions(o, settings); !error.empty()) return badInput(error);
  settings.paper_defaults = o.paper_defaults;
  settings.simplify = !o.no_simplify;
  settings.simplify_time_s = o.simplify_time_s;
  settings.trace_path = o.trace;
  settings.alternative_paths = !o.no_alternative_paths;
  settings.shortcut_child_paths = !o.no_child_shortcuts;
  if (o.block_moves) settings.block_moves = *o.block_moves;
  if (o.restart_unit) settings.restart_unit_iterations = *o.restart_unit;
  if (o.fallback_after) settings.fallback_after_iterations = *o.fallback_after;
  if (o.fallback_stall) settings.fallback_stall_iterations = *o.fallback_stall;
  settings.budgeted_parallel_sections = !o.unbudgeted_sections;
  if (o.fiber_rest_bias) settings.fiber_rest_bias = *o.fiber_rest_bias;
  settings.prioritized_sections = !o.no_prioritized_sections;
  if (o.prioritized_section_iterations) settings.prioritized_section_iterations = *o.prioritized_section_iterations;
  settings.tcp_nearest = !o.joint_nearest;
  settings.timed_nearest = !o.untimed_nearest;
  settings.time_branches = !o.no_time_branches;
  settings.time_route_novelty = !o.no_time_route_novelty;
  settings.time_shortcut_published = !o.no_time_shortcut_published;
  settings.time_route_walls = !o.no_time_route_walls;
  settings.time_child_margins = !o.no_time_child_margins;
  settings.tcp_box_samples = o.tcp_box_samples;
  settings.arm_root_share = o.arm_root_share;
  settings.unsolved_share = o.unsolved_share;
  settings.goal_posture_share = o.goal_posture_share;
  if (o.task_rrt_mode != "fair" && o.task_rrt_mode != "authors")
    return badInput("--task-rrt-mode: unknown mode '" + o.task_rrt_mode + "' (fair, authors)");
  settings.task_rrt_mode = o.task_rrt_mode == "authors" ? engine::PlannerSettings::TaskRrtMode::Authors
                                                        : engine::PlannerSettings::TaskRrtMode::Fair;
  // The solve ends early enough to write the result files within the budget as well.
  scheduler::StopToken stop;
  stop.setDeadline(call_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                    std::min(o.time_limit_s, 1e9) * (1.0 - kOutputShare))));
  const engine::Result result = engine::solve(problem, settings, &stop);
  if (result.status == engine::Status::InvalidInput) return badInput(problem.source + ": " + result.message);
  if (result.status == engine::Status::InternalError) return internalError(result.message);
  const nlohmann::json json = cli::resultToJson(problem, result, {o.scenario, o.seed, o.threads, o.tree});
  if (!o.output.empty()) cli::writeJson(json, o.output);
  if (!o.svg.empty()) cli::writeSceneSvg(problem, result, o.svg);
  if (!o.quiet) {
    std::printf("scenario     %s (%s, %zu robots, %d DoF)\n", o.scenario.c_str(), problem.name.c_str(),
                problem.robots.size(), problem.space.dof());
    std::printf("planner      %s (range %.3g from %s, goal bias %.3g from %s, %d thread%s, seed %llu)\n",
                result.planner.c_str(), result.range, settingSource(result.range_source), result.goal_bias,
                settingSource(result.goal_bias_source), o.threads, o.threads == 1 ? "" : "s",
                static_cast<unsigned long long>(o.seed));
    std::printf("solved       %s (%s)\n", result.solved() ? "yes" : "no", engine::toString(result.status));
    std::printf("time         %.3f s\n", result.time_s);
    std::printf("iterations   %llu (%.0f /s)\n", static_cast<unsigned long long>(result.iterations),
                result.time_s > 0 ? result.iterations / result.time_s : 0.0);
    std::printf("vertices     %llu\n", static_cast<unsigned long long>(result.vertices));
    std::printf("checks       %llu state validity checks\n", static_cast<unsigned long long>(result.collision_checks));
    std::printf("path         %zu states, length %.3f (%s metric)\n", result.path.size(),
                json["path_length"].get<double>(),
                problem.space.metric() == spaces::Metric::LInfinity ? "L-infinity" : "L2");
    if (!result.raw_path.empty())
      std::printf("shortened    from %zu states, length %.3f, in %.3f s\n", result.raw_path.size(),
                  result.raw_path_length, result.simplify_time_s);
    if (result.nodes.size() > 1) {
      std::printf("tree         %s, %zu nodes\n", engine::toString(settings.tree), result.nodes.size());
      for (const auto& n : result.nodes)
        std::printf("  %-24s dim %-3d vertices %-8llu iterations %-8llu solved at %s\n", n.name.c_str(), n.dimension,
                    static_cast<unsigned long long>(n.vertices), static_cast<unsigned long long>(n.iterations),
                    n.first_solution_s < 0 ? "-" : (std::to_string(n.first_solution_s) + " s").c_str());
      if (!result.fallback_nodes.empty())
        std::printf("fallback     prioritized chain over the root's children%s\n",
                    result.solved_by_fallback ? ": solved the problem" : "");
      for (const auto& n : result.fallback_nodes)
        std::printf("  %-24s dim %-3d vertices %-8llu iterations %-8llu solved at %s\n", n.name.c_str(), n.dimension,
                    static_cast<unsigned long long>(n.vertices), static_cast<unsigned long long>(n.iterations),
                    n.first_solution_s < 0 ? "-" : (std::to_string(n.first_solution_s) + " s").c_str());
    }
    if (!o.output.empty()) std::printf("wrote        %s\n", o.output.c_str());
    if (!o.svg.empty()) std::printf("wrote        %s\n", o.svg.c_str());
  }
  return result.solved() ? 0 : 1;
}

int runList() {
  std::printf("catalogue: %s\n", scenarios::catalogueDir().c_str());
  std::printf("%-28s %-8s %-5s %s\n", "scenario", "robots", "DoF", "robot types");
  for (const auto& entry : scenarios::catalogue()) {
    try {
      const engine::Problem p = scenarios::loadFile(entry.path);
      std::string types;
      for (const auto& r : p.robots)
        if (types.find(r.model->typeName()) == std::string::npos) types += (types.empty() ? "" : ", ") + r.model->typeName();
      std::printf("%-28s %-8zu %-5d %s\n", entry.name.c_str(), p.robots.size(), p.space.dof(), types.c_str());
    } catch (const std::exception& e) {
      std::printf("%-28s (does not load: %s)\n", entry.name.c_str(), e.what());
    }
  }
  return 0;
}

// The `path` of a result file as root states; returns an exit code (0 when it could be read).
// With `status`, also the result's status (Exact when the file has none a fibtree result would).
int readResultPath(const std::string& result_file, const engine::Problem& problem, std::vector<std::vector<double>>& states,
                   engine::Status* status = nullptr) {
  try {
    const nlohmann::json result = cli::readResultFile(result_file);
    states = cli::resultPath(result, problem, result_file);
    if (status) {
      *status = engine::Status::Exact;
      const auto it = result.find("status");
      for (int k = 0; it != result.end() && it->is_string() && k <= static_cast<int>(engine::Status::InternalError); ++k)
        if (it->get<std::string>() == engine::toString(static_cast<engine::Status>(k))) *status = static_cast<engine::Status>(k);
    }
  } catch (const cli::InputError& e) {
    return badInput(e.what());
  }
  return 0;
}

int runRender(const std::string& scenario, const std::string& result_file, const std::string& out_dir, int frames,
              const std::string& from_text, const std::string& data_dir) {
  cli::ViewFrom from = cli::ViewFrom::Auto;
  try {
    from = cli::parseViewFrom(from_text);
  } catch (const std::invalid_argument& e) {
    return badInput(e.what());
  }
  const engine::Problem problem = loadScenario(scenario, data_dir);
  engine::Result result;
  if (const int code = readResultPath(result_file, problem, result.path, &result.status)) return code;
  if (result.path.empty()) return badInput(result_file + ": path: is empty, nothing to render");
  result.planner = "render of " + result_file;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return badInput("--out: cannot create the folder " + out_dir + " (" + ec.message() + ")");
  cli::writeSceneSvg(problem, result, (std::filesystem::path(out_dir) / "scene.svg").string(), nullptr, "", from);
  const auto files = cli::writeRenderFrames(problem, result, out_dir, frames, from);
  std::printf("wrote %s/scene.svg and %zu frames (%s ... %s)\n", out_dir.c_str(), files.size(), files.front().c_str(),
              files.back().c_str());
  return 0;
}

int runView(const std::string& scenario, const std::string& result_file, const std::string& out, const cli::ViewOptions& options,
            const std::string& data_dir) {
  const engine::Problem problem = loadScenario(scenario, data_dir);
  const cli::ViewSummary summary = cli::writeViewPage(problem, cli::readResultFile(result_file), options, out);
  std::printf("wrote %s (%.1f MB: %d links, %d meshes, %d frames", out.c_str(), summary.bytes / 1048576.0, summary.links,
              summary.meshes, summary.frames);
  if (options.search_trees)
    std::printf(", search trees: %zu of %zu points%s", summary.tree_vertices_shown, summary.tree_vertices_total,
                summary.capped ? ", thinned to fit" : "");
  std::printf(")\n");
  return 0;
}

int runCheck(const std::string& scenario, const std::string& result_file, double resolution, const std::string& data_dir) {
  // Below 1e-6 of an extent one segment could take minutes to check.
  if (!(resolution >= 1e-6 && resolution <= 1)) return badInput("--resolution: must be a number in [1e-6, 1]");
  const engine::Problem problem = loadScenario(scenario, data_dir);
  std::vector<std::vector<double>> states;
  if (const int code = readResultPath(result_file, problem, states)) return code;
  const engine::PathCheck check = engine::checkPath(problem, states, resolution);
  if (check.valid) {
    std::printf("valid: %zu states, every segment checked at %.2g of each robot's extent\n", states.size(), resolution);
    return 0;
  }
  std::printf("invalid: %s\n", check.reason.c_str());
  if (!check.state.empty()) {
    std::printf("configuration:");
    for (double v : problem.space.toConfig(check.state.data())) std::printf(" %.6g", v);
    std::printf("\n");
  }
  return 1;
}

// Validators whose messages fit on one line and say what is expected.
CLI::Validator numberAtLeast(double lo, bool inclusive) {
  const std::string want = std::string("a number ") + (inclusive ? ">= " : "> ") + CLI::detail::to_string(lo);
  return CLI::Validator(
      [lo, inclusive, want](std::string& value) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(value, &used);
          if (used == value.size() && std::isfinite(v) && (inclusive ? v >= lo : v > lo)) return {};
        } catch (const std::exception&) {
        }
        return "expected " + want + ", got '" + value + "'";
      },
      want);
}

}  // namespace

int main(int argc, char** argv) {
  const Clock::time_point call_start = processStart(Clock::now());
  CLI::App app{"fibtree: multi-robot motion planning with fibration trees"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "fibtree 0.1.0");

  SolveOptions solve;
  auto* solve_cmd = app.add_subcommand("solve", "Solve a scenario and report the result");
  solve_cmd->add_option("scenario", solve.scenario, "Built-in scenario name or YAML file")->required();
  solve_cmd->add_option("--planner", solve.planner,
                        "fibration-rrt | rrt | ompl-rrt | ompl-prrt | ompl-est | ompl-fmt | ompl-lbtrrt | ompl-qrrt | drrt | task-rrt");
  solve_cmd->add_option("--drrt-roadmap-time", solve.drrt_roadmap_time_s, "drrt: PRM seconds per robot (default 1)")
      ->check(numberAtLeast(0, false));
  solve_cmd->add_option("--time-limit", solve.time_limit_s, "Time budget in seconds")->check(numberAtLeast(0, true));
  solve_cmd->add_option("--seed", solve.seed, "Random seed");
  solve_cmd->add_option("--threads", solve.threads, "Worker threads (default: all cores)")->check(numberAtLeast(0, false));
  solve_cmd->add_option("--range", solve.range, "Extension range (default 0.2 x the space's extent)")->check(numberAtLeast(0, false));
  solve_cmd->add_option("--goal-bias", solve.goal_bias, "Goal bias")->check(CLI::Range(0.0, 1.0));
  solve_cmd->add_option("--output", solve.output, "Write the result as JSON");
  solve_cmd->add_option("--svg", solve.svg, "Write a top-down picture");
  solve_cmd->add_option("--data-dir", solve.data_dir, "Folder that scenario file names resolve against");
  solve_cmd->add_option("--tree", solve.tree, "Fibration tree: scenario | none | decomposition | prioritization");
  solve_cmd->add_option("--goal-mode", solve.goal_mode, "top-down | bottom-up (default: the scenario's, else top-down)");
  solve_cmd->add_option("--selector", solve.selector, "Node selection: exponential | uniform | last-node");
  solve_cmd->add_flag("--no-section-search", solve.no_section_search, "Skip the path-section search");
  solve_cmd->add_option("--max-vertices", solve.max_vertices, "Bound on each tree's vertices (status vertex-limit)")
      ->check(numberAtLeast(1, true));
  solve_cmd->add_option("--max-memory", solve.max_memory_mb, "Bound on the trees' memory in MB (status memory-limit)")
      ->check(numberAtLeast(0, false));
  solve_cmd->add_flag("--deterministic", solve.deterministic,
                      "Bit-identical results for a seed at any thread count (fibration-rrt)");
  solve_cmd->add_option("--save-trees", solve.save_trees,
                        "Keep up to N vertices of each search tree in the result (for fibtree view --tree)")
      ->check(numberAtLeast(1, true));
  solve_cmd->add_flag("--quiet", solve.quiet, "Print nothing");
  solve_cmd->add_option("--trace", solve.trace, "Write a JSON-lines trace of the Fibration-RRT search to this file");
  solve_cmd->add_flag("--paper-defaults", solve.paper_defaults,
                      "The paper's search exactly (no tail remedies, no shortcutting)");
  solve_cmd->add_flag("--no-simplify", solve.no_simplify, "Return the planner's path as it is (no shortcutting)");
  solve_cmd->add_option("--simplify-time", solve.simplify_time_s, "Wall-clock bound on shortcutting the path, seconds (default: 5 % of the search's collision work, no clock)")
      ->check(numberAtLeast(0, true));
  solve_cmd->add_flag("--no-alternative-paths", solve.no_alternative_paths,
                      "Solved nodes publish only their first path (tail remedy off)");
  solve_cmd->add_flag("--no-child-shortcuts", solve.no_child_shortcuts,
                      "Nodes below the root publish their paths unshortened (tail remedy off)");
  solve_cmd->add_option("--block-moves", solve.block_moves,
                        "Share of a parallel fibration's iterations that move one child only (default 0: off)")
      ->check(CLI::Range(0.0, 1.0));
  solve_cmd->add_option("--restart-unit", solve.restart_unit,
                        "Restart a stalled root after unit x luby(k) iterations (default 0: never)");
  solve_cmd->add_option("--fallback-after", solve.fallback_after,
                        "A parallel root unsolved after N of its iterations shares its work with a prioritized chain "
                        "(default 4000; 0: never)");
  solve_cmd->add_option("--fallback-stall", solve.fallback_stall,
                        "... or once the root has gone N iterations without cutting its goal distance by 1 %, "
                        "or its section search found no order of its children's paths (default 500; 0: only --fallback-after)");
  solve_cmd->add_flag("--unbudgeted-sections", solve.unbudgeted_sections,
                      "Parallel section search as Alg. 6: whole team checked, run to its end when the node starts "
                      "(tail remedy off)");
  solve_cmd->add_option("--fiber-rest-bias", solve.fiber_rest_bias,
                        "Share of the samples whose arm and yaw over a base planned below stay near the start-goal "
                        "segment (default 0.5; 0: uniform)")
      ->check(CLI::Range(0.0, 1.0));
  solve_cmd->add_flag("--no-prioritized-sections", solve.no_prioritized_sections,
                      "A sequential node whose section search fails does not plan its new robots along its child's "
                      "path (tail remedy off)");
  solve_cmd->add_option("--prioritized-section-iterations", solve.prioritized_section_iterations,
                        "Iterations of that search (default 2000)");
  solve_cmd->add_flag("--joint-nearest", solve.joint_nearest,
                      "Task-space nodes find nearest neighbours by the joint metric, not by their TCPs");
  solve_cmd->add_flag("--untimed-nearest", solve.untimed_nearest,
                      "Timed nodes find nearest neighbours by their metric alone, not among the vertices that reach the sample in time");
  solve_cmd->add_flag("--no-time-branches", solve.no_time_branches,
                      "A time fiber's section search follows only the paths its child publishes, not other branches of its tree");
  solve_cmd->add_flag("--no-time-route-novelty", solve.no_time_route_novelty,
                      "A time fiber's branch paths are drawn uniformly, not as the most novel of several against the routes tried");
  solve_cmd->add_flag("--no-time-shortcut-published", solve.no_time_shortcut_published,
                      "A time fiber times the paths its arm child publishes as they are, not shortcut");
  solve_cmd->add_flag("--no-time-route-walls", solve.no_time_route_walls,
                      "A time fiber's section search times base paths that pass where an earlier section was blocked for good");
  solve_cmd->add_flag("--no-time-child-margins", solve.no_time_child_margins,
                      "A time fiber's child checks its robots with its own margins, not those of the node above");
  solve_cmd->add_option("--tcp-box-samples", solve.tcp_box_samples,
                        "Share of a root-over-arms' samples with every TCP uniform in its box (default 0: restriction samples only)")
      ->check(CLI::Range(0.0, 1.0));
  solve_cmd->add_option("--arm-root-share", solve.arm_root_share,
                        "Selection weight factor of a node over task-space arms (default 4; 1: the paper's criterion)")
      ->check(CLI::PositiveNumber);
  solve_cmd->add_option("--unsolved-share", solve.unsolved_share,
                        "Selection weight factor of the unsolved nodes that may be expanded (default 16; 1: the paper's criterion)")
      ->check(CLI::PositiveNumber);
  solve_cmd->add_option("--goal-posture-share", solve.goal_posture_share,
                        "Search work share of a node over task-space arms spent moving the TCPs one arm at a time towards collision-free goal postures (default 4; 0: off)")
      ->check(CLI::NonNegativeNumber);
  solve_cmd->add_option("--task-rrt-mode", solve.task_rrt_mode,
                        "task-rrt: fair (every arm samples its TCP box; default) | authors (RRTtask as the paper ran it)");

  std::string tree_scenario, tree_choice = "scenario", tree_data_dir;
  bool tree_dot = false;
  auto* tree_cmd = app.add_subcommand("tree", "Print the fibration tree of a scenario");
  tree_cmd->add_option("scenario", tree_scenario, "Built-in scenario name or YAML file")->required();
  tree_cmd->add_option("--tree", tree_choice, "scenario | none | decomposition | prioritization");
  tree_cmd->add_flag("--dot", tree_dot, "Print Graphviz DOT");
  tree_cmd->add_option("--data-dir", tree_data_dir, "Folder that scenario file names resolve against");

  auto* list_cmd = app.add_subcommand("list", "List the built-in scenarios");

  std::string check_scenario, check_result, check_data_dir;
  double check_resolution = 0.0001;
  auto* check_cmd = app.add_subcommand("check", "Re-validate the path of a result file from scratch");
  check_cmd->add_option("scenario", check_scenario, "Built-in scenario name or YAML file")->required();
  check_cmd->add_option("result", check_result, "Result JSON (only its 'path' key is read)")->required();
  check_cmd->add_option("--resolution", check_resolution, "Check step as a fraction of each robot's extent");
  check_cmd->add_option("--data-dir", check_data_dir, "Folder that scenario file names resolve against");

  std::string render_scenario, render_result, render_out = "render", render_data_dir, render_from = "auto";
  int render_frames = 24;
  auto* render_cmd = app.add_subcommand("render", "Draw a result's path as one SVG per evenly spaced moment");
  render_cmd->add_option("scenario", render_scenario, "Built-in scenario name or YAML file")->required();
  render_cmd->add_option("result", render_result, "Result JSON (only its 'path' key is read)")->required();
  render_cmd->add_option("--out", render_out, "Output folder (default render/)");
  render_cmd->add_option("--frames", render_frames, "Number of frames (default 24)")->check(numberAtLeast(1, true));
  render_cmd->add_option("--from", render_from,
                         "Side the pictures are seen from: auto (default; above, or a wall task face on), +z, -z, +x, -x, +y, -y");
  render_cmd->add_option("--data-dir", render_data_dir, "Folder that scenario file names resolve against");

  std::string view_scenario, view_result, view_out = "view.html", view_data_dir;
  cli::ViewOptions view;
  double view_max_mb = 20;
  auto* view_cmd = app.add_subcommand("view", "Write one self-contained HTML page that plays a result in 3-D");
  view_cmd->add_option("scenario", view_scenario, "Built-in scenario name or YAML file")->required();
  view_cmd->add_option("result", view_result, "Result JSON of fibtree solve")->required();
  view_cmd->add_option("--out", view_out, "Output page (default view.html)");
  view_cmd->add_option("--frames", view.frames, "Poses along the path, evenly spaced by length (default 240)")
      ->check(numberAtLeast(2, true));
  view_cmd->add_flag("--tree", view.search_trees, "Draw the search trees the result carries (solve --save-trees)");
  view_cmd->add_option("--max-mb", view_max_mb, "Size the search trees are thinned to fit (default 20 MB)")
      ->check(numberAtLeast(1, true));
  view_cmd->add_option("--data-dir", view_data_dir, "Folder that scenario file names resolve against");

  cli::BenchOptions bench;
  std::string bench_planners, bench_threads;
  auto* bench_cmd = app.add_subcommand("bench", "Benchmark planners on scenarios");
  std::string bench_shard;
  bench_cmd->add_option("scenarios", bench.scenarios, "Built-in names or YAML files");
  bench_cmd->add_option("--campaign", bench.campaigns,
                        "The authors' benchmark file(s) (their planners, runs and limits; repeatable)");
  bench_cmd->add_option("--time-scale", bench.time_scale,
                        "Multiply every time limit (and dRRT roadmap time) by this, e.g. 0.01 for a quick pass")
      ->check(numberAtLeast(0, false));
  bench_cmd->add_option("--shard", bench_shard, "Run slice I of N of the run list (I/N, 1 <= I <= N)");
  bench_cmd->add_option("--planners", bench_planners, "Comma-separated planner[:tree] (default fibration-rrt,rrt,ompl-rrt)");
  bench_cmd->add_option("--runs", bench.runs, "Runs per planner and scenario (with --campaign: replaces each entry's run_count)")->check(numberAtLeast(0, false));
  bench_cmd->add_option("--time-limit", bench.time_limit_s, "Time budget per run in seconds")->check(numberAtLeast(0, true));
  bench_cmd->add_option("--threads", bench_threads, "Comma-separated thread counts (default 1)");
  bench_cmd->add_option("--seed", bench.seed, "Seed of the first run");
  bench_cmd->add_option("--out", bench.out_dir, "Output folder");
  bench_cmd->add_option("--data-dir", bench.data_dir, "Folder that scenario file names resolve against");
  bench_cmd->add_flag("--planner-defaults", bench.planner_defaults,
                      "Ignore the scenarios' planner_settings (default: apply them, as solve does)");
  bench_cmd->add_flag("--view", bench.view, "Also write a 3-D page per scenario for each planner's best run");

  cli::GraphOptions graph;
  auto* graph_cmd = app.add_subcommand("graph", "Merge the runs.csv of bench shards into one table and success graphs");
  graph_cmd->add_option("logs", graph.inputs, "runs.csv files or the folders holding them")->required();
  graph_cmd->add_option("--out", graph.out_dir, "Output folder (default bench-merged/)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return badInput(e.what());
  }

  try {
    if (*solve_cmd) return runSolve(solve, call_start);
    if (*list_cmd) return runList();
    if (*tree_cmd) {
      const auto choice = engine::parseTreeChoice(tree_choice);
      if (!choice) return badInput("--tree: unknown tree '" + tree_choice + "'");
      const engine::Problem problem = loadScenario(tree_scenario, tree_data_dir);
      const engine::FibrationTree tree = engine::buildTree(problem, *choice);
      std::fputs((tree_dot ? tree.dot() : tree.describe()).c_str(), stdout);
      return 0;
    }
    if (*render_cmd) return runRender(render_scenario, render_result, render_out, render_frames, render_from, render_data_dir);
    if (*view_cmd) {
      view.result_file = view_result;
      view.max_bytes = static_cast<std::size_t>(std::min(view_max_mb, 1e6) * (1 << 20));
      return runView(view_scenario, view_result, view_out, view, view_data_dir);
    }
    if (*check_cmd) return runCheck(check_scenario, check_result, check_resolution, check_data_dir);
    if (*bench_cmd) {
      auto split = [](const std::string& s) {
        std::vector<std::string> out;
        std::string item;
        for (char c : s + ",") {
          if (c == ',') {
            if (!item.empty()) out.push_back(item);
            item.clear();
          } else {
            item += c;
          }
        }
        return out;
      };
      if (!bench_planners.empty()) bench.planners = split(bench_planners);
      if (!bench_threads.empty()) {
        bench.threads.clear();
        for (const auto& t : split(bench_threads)) {
          try {
            const int n = std::stoi(t);
            if (n < 1) throw std::invalid_argument(t);
            bench.threads.push_back(n);
          } catch (const std::exception&) {
            return badInput("--threads: '" + t + "' is not a positive integer");
          }
        }
      }
      if (bench_cmd->count("--runs") > 0) bench.campaign_runs = bench.runs;
      if (!bench_shard.empty()) {
        std::string error;
        if (!cli::parseShard(bench_shard, bench, error)) return badInput(error);
      }
      return cli::runBench(bench);
    }
    if (*graph_cmd) {
      return cli::runGraph(graph);
    }
  } catch (const scenarios::ScenarioError& e) {
    return badInput(e.what());
  } catch (const cli::InputError& e) {
    return badInput(e.what());
  } catch (const cli::OutputError& e) {
    return badInput(e.what());
  } catch (const std::invalid_argument& e) {  // a library call refusing the input it was given
    return badInput(e.what());
  } catch (const std::exception& e) {
    return internalError(e.what());
  }
  return 0;
}
