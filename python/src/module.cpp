// fibtree's Python module (_fibtree, re-exported by the fibtree package): load, solve, check.
// solve() runs the planner on a thread of its own with the GIL released; the calling thread waits,
// polling Ctrl-C (PyErr_CheckSignals) and the caller's StopToken, and trips the solve's token.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fibtree/engine/path_check.hpp"
#include "fibtree/engine/planner.hpp"
#include "fibtree/scenarios/loader.hpp"

namespace py = pybind11;

namespace fibtree::python {
namespace {

using engine::Problem;

// A solve's outcome with the path in two contiguous buffers that numpy arrays view (no copy).
struct PyResult {
  engine::Result result;  // its `path` is moved into `states`
  int dof = 0, storage = 0;
  std::vector<double> configs;  // N x dof, the user-facing configurations
  std::vector<double> states;   // N x storage, the planner's storage layout
};

// Threading: request() from any Python thread; a solve reads it, never writes it.
struct PyStopToken {
  scheduler::StopToken token;
};

[[noreturn]] void badInput(const std::string& field, const std::string& why) {
  throw std::invalid_argument(field + ": " + why);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

template <typename T>
T parsed(const std::optional<T>& value, const std::string& field, const std::string& name, const std::string& allowed) {
  if (!value) badInput(field, "unknown value '" + name + "' (one of " + allowed + ")");
  return *value;
}

engine::PlannerSettings makeSettings(const std::string& planner, const std::string& tree, double time_limit,
                                     std::uint64_t seed, int threads, std::optional<double> range,
                                     std::optional<double> goal_bias, std::optional<std::string> goal_mode,
                                     std::optional<std::string> selector, std::optional<bool> section_search,
                                     bool deterministic, std::optional<std::size_t> max_vertices,
                                     std::optional<double> max_memory_mb) {
  engine::PlannerSettings s;
  s.planner = parsed(engine::parsePlanner(planner), "planner", planner, joined(engine::plannerNames()));
  s.tree = parsed(engine::parseTreeChoice(tree), "tree", tree, "scenario, none, decomposition, prioritization");
  if (!(time_limit > 0)) badInput("time_limit", "must be > 0 seconds");
  s.time_limit_s = time_limit;
  s.seed = seed;
  if (threads < 1) badInput("threads", "must be >= 1");
  s.threads = threads;
  if (range && !(*range > 0)) badInput("range", "must be > 0");
  s.range = range;
  if (goal_bias && !(*goal_bias >= 0 && *goal_bias <= 1)) badInput("goal_bias", "must be in [0, 1]");
  s.goal_bias = goal_bias;
  if (goal_mode) s.goal_mode = parsed(engine::parseGoalMode(*goal_mode), "goal_mode", *goal_mode, "top-down, bottom-up");
  if (selector)
    s.selector = parsed(engine::parseSelector(*selector), "selector", *selector, "exponential, uniform, last-node");
  s.section_search = section_search;
  s.deterministic = deterministic;
  if (max_vertices) {
    if (*max_vertices < 1) badInput("max_vertices", "must be >= 1");
    s.max_vertices = *max_vertices;
  }
  if (max_memory_mb && !(*max_memory_mb > 0)) badInput("max_memory_mb", "must be > 0");
  s.max_memory_mb = max_memory_mb;
  return s;
}

// Runs the solve on its own thread; the caller (holding the GIL) waits with the GIL released.
engine::Result solveInterruptibly(const Problem& problem, const engine::PlannerSettings& settings,
                                  const PyStopToken* caller_stop) {
  scheduler::StopToken stop;  // this call's own: Ctrl-C and the caller's token trip it
  std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;
  engine::Result result;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      result = engine::solve(problem, settings, &stop);
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard lock(mutex);
    finished = true;
    finished_cv.notify_one();
  });

  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::unique_lock lock(mutex);
    while (!finished_cv.wait_for(lock, std::chrono::milliseconds(10), [&] { return finished; })) {
      if (caller_stop && caller_stop->token.stopRequested()) stop.requestStop(scheduler::StopReason::Cancelled);
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) interrupted = true;  // the Python error stays set
      }
      if (interrupted) stop.requestStop(scheduler::StopReason::Cancelled);
      lock.lock();
    }
  }
  worker.join();
  if (interrupted) throw py::error_already_set();  // KeyboardInterrupt (or the handler's error)
  if (failure) std::rethrow_exception(failure);
  return result;
}

std::shared_ptr<PyResult> toPython(const Problem& problem, engine::Result result) {
  auto out = std::make_shared<PyResult>();
  out->dof = problem.space.dof();
  out->storage = problem.space.storageSize();
  out->configs.resize(result.path.size() * static_cast<std::size_t>(out->dof));
  out->states.reserve(result.path.size() * static_cast<std::size_t>(out->storage));
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    problem.space.toConfig(result.path[i].data(), out->configs.data() + i * static_cast<std::size_t>(out->dof));
    out->states.insert(out->states.end(), result.path[i].begin(), result.path[i].end());
  }
  result.path.clear();
  result.path.shrink_to_fit();
  out->result = std::move(result);
  return out;
}

// A read-only (rows x cols) view of `data`, kept alive by `owner`.
py::array view(std::vector<double>& data, int cols, py::handle owner) {
  const auto rows = static_cast<py::ssize_t>(cols > 0 ? data.size() / static_cast<std::size_t>(cols) : 0);
  py::array_t<double> array({rows, static_cast<py::ssize_t>(cols)},
                            {static_cast<py::ssize_t>(sizeof(double)) * cols, static_cast<py::ssize_t>(sizeof(double))},
                            data.data(), owner);
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

// `path` as N x dof configurations or N x storage states, into storage-layout states.
std::vector<std::vector<double>> statesFrom(const Problem& problem, const py::object& path) {
  const int dof = problem.space.dof(), storage = problem.space.storageSize();
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(path);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 2 || (a.shape(1) != dof && a.shape(1) != storage))
    badInput("path", "expected an (N, " + std::to_string(dof) + ") array of configurations" +
                         (storage != dof ? " or (N, " + std::to_string(storage) + ") of states" : std::string()));
  const bool configs = a.shape(1) == dof;
  std::vector<std::vector<double>> states;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const double* row = a.data(i, 0);
    if (configs)
      states.push_back(problem.space.fromConfig(std::span<const double>(row, static_cast<std::size_t>(dof))));
    else
      states.emplace_back(row, row + storage);
  }
  return states;
}

}  // namespace
}  // namespace fibtree::python

PYBIND11_MODULE(_fibtree, m) {
  using namespace fibtree;
  using python::PyResult;
  using python::PyStopToken;
  m.doc() = "fibtree: multi-robot motion planning with fibration trees";

  // Bad input: scenario files (file: field: why) and arguments (field: why).
  static py::exception<std::invalid_argument> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenarios::ScenarioError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });

  py::enum_<engine::Status>(m, "Status")
      .value("Exact", engine::Status::Exact)
      .value("Approximate", engine::Status::Approximate)
      .value("Timeout", engine::Status::Timeout)
      .value("Cancelled", engine::Status::Cancelled)
      .value("InvalidInput", engine::Status::InvalidInput)
      .value("VertexLimit", engine::Status::VertexLimit)
      .value("MemoryLimit", engine::Status::MemoryLimit)
      .value("InternalError", engine::Status::InternalError)
      .def("__str__", [](engine::Status s) { return engine::toString(s); });

  // Threading: immutable once loaded; several threads may solve the same Problem at once.
  py::class_<engine::Problem, std::shared_ptr<engine::Problem>>(m, "Problem")
      .def_readonly("name", &engine::Problem::name)
      .def_readonly("source", &engine::Problem::source)
      .def_property_readonly("dof", [](const engine::Problem& p) { return p.space.dof(); })
      .def_property_readonly("storage_size", [](const engine::Problem& p) { return p.space.storageSize(); })
      .def_property_readonly("robots",
                             [](const engine::Problem& p) {
                               std::vector<std::pair<std::string, std::string>> robots;
                               for (const auto& r : p.robots) robots.emplace_back(r.name, r.model->typeName());
                               return robots;
                             })
      .def_property_readonly("start", [](const engine::Problem& p) { return py::array(py::cast(p.space.toConfig(p.start.data()))); })
      .def_property_readonly("goal", [](const engine::Problem& p) { return py::array(py::cast(p.space.toConfig(p.goal.data()))); })
      .def_readonly("goal_threshold", &engine::Problem::goal_threshold)
      .def_property_readonly("axes", &engine::Problem::axisNames)  // one name per path column
      .def("__repr__", [](const engine::Problem& p) {
        return "<fibtree.Problem '" + p.name + "': " + std::to_string(p.robots.size()) + " robots, " +
               std::to_string(p.space.dof()) + " DoF>";
      });

  py::class_<engine::NodeStats>(m, "NodeStats")
      .def_readonly("name", &engine::NodeStats::name)
      .def_readonly("dimension", &engine::NodeStats::dimension)
      .def_readonly("vertices", &engine::NodeStats::vertices)
      .def_readonly("iterations", &engine::NodeStats::iterations)
      .def_readonly("first_solution_s", &engine::NodeStats::first_solution_s)
      .def("__repr__", [](const engine::NodeStats& n) {
        return "<NodeStats " + n.name + ": " + std::to_string(n.vertices) + " vertices>";
      });

  py::class_<PyResult, std::shared_ptr<PyResult>>(m, "Result")
      .def_property_readonly("status", [](const PyResult& r) { return r.result.status; })
      .def_property_readonly("solved", [](const PyResult& r) { return r.result.solved(); })
      .def_property_readonly("planner", [](const PyResult& r) { return r.result.planner; })
      .def_property_readonly("path", [](py::object self) {
        auto& r = self.cast<PyResult&>();
        return python::view(r.configs, r.dof, self);
      }, "(N, dof) float64 configurations, start first (a read-only view, not a copy)")
      .def_property_readonly("states", [](py::object self) {
        auto& r = self.cast<PyResult&>();
        return python::view(r.states, r.storage, self);
      }, "(N, storage_size) float64 states in the planner's storage layout")
      .def_property_readonly("time_s", [](const PyResult& r) { return r.result.time_s; })
      .def_property_readonly("iterations", [](const PyResult& r) { return r.result.iterations; })
      .def_property_readonly("vertices", [](const PyResult& r) { return r.result.vertices; })
      .def_property_readonly("collision_checks", [](const PyResult& r) { return r.result.collision_checks; })
      .def_property_readonly("goal_distance", [](const PyResult& r) { return r.result.goal_distance; })
      .def_property_readonly("tree_bytes", [](const PyResult& r) { return r.result.tree_bytes; })
      .def_property_readonly("range", [](const PyResult& r) { return r.result.range; })
      .def_property_readonly("goal_bias", [](const PyResult& r) { return r.result.goal_bias; })
      .def_property_readonly("nodes", [](const PyResult& r) { return r.result.nodes; })
      .def_property_readonly("fallback_nodes", [](const PyResult& r) { return r.result.fallback_nodes; },
                             "the prioritized fallback chain's nodes, root first (empty when it never ran)")
      .def_property_readonly("solved_by_fallback", [](const PyResult& r) { return r.result.solved_by_fallback; })
      .def_property_readonly("message", [](const PyResult& r) { return r.result.message; })
      .def("__repr__", [](const PyResult& r) {
        return std::string("<fibtree.Result ") + engine::toString(r.result.status) + ", " +
               std::to_string(r.dof > 0 ? r.configs.size() / static_cast<std::size_t>(r.dof) : 0) + " states, " +
               std::to_string(r.result.time_s) + " s>";
      });

  py::class_<PyStopToken, std::shared_ptr<PyStopToken>>(m, "StopToken",
                                                       "Cancels the solves it is passed to; request() from any thread")
      .def(py::init<>())
      .def("request", [](PyStopToken& t) { t.token.requestStop(scheduler::StopReason::Cancelled); })
      .def_property_readonly("requested", [](const PyStopToken& t) { return t.token.stopRequested(); });

  py::class_<engine::PathCheck>(m, "CheckResult")
      .def_readonly("valid", &engine::PathCheck::valid)
      .def_readonly("segment", &engine::PathCheck::segment)
      .def_readonly("reason", &engine::PathCheck::reason)
      .def("__bool__", [](const engine::PathCheck& c) { return c.valid; })
      .def("__repr__", [](const engine::PathCheck& c) {
        return c.valid ? std::string("<CheckResult valid>") : "<CheckResult invalid: " + c.reason + ">";
      });

  m.def("catalogue", [] {
    std::vector<std::string> names;
    for (const auto& e : scenarios::catalogue()) names.push_back(e.name);
    return names;
  }, "Names of the built-in scenarios");
  m.def("catalogue_dir", &scenarios::catalogueDir, "The folder holding the built-in scenarios");

  m.def("load", [](const std::string& scenario, const std::string& data_dir) {
    scenarios::LoadOptions options;
    options.data_dir = data_dir;
    return std::make_shared<engine::Problem>(scenarios::loadFile(scenarios::resolve(scenario), options));
  }, py::arg("scenario"), py::arg("data_dir") = "",
        "A built-in scenario by name or a scenario YAML file; raises InputError naming the file and field");

  m.def("solve",
        [](const engine::Problem& problem, const std::string& planner, const std::string& tree, double time_limit,
           std::uint64_t seed, int threads, std::optional<double> range, std::optional<double> goal_bias,
           std::optional<std::string> goal_mode, std::optional<std::string> selector,
           std::optional<bool> section_search, bool deterministic, std::optional<std::size_t> max_vertices,
           std::optional<double> max_memory_mb, std::shared_ptr<PyStopToken> stop) {
          const engine::PlannerSettings settings =
              python::makeSettings(planner, tree, time_limit, seed, threads, range, goal_bias, goal_mode, selector,
                                   section_search, deterministic, max_vertices, max_memory_mb);
          engine::Result result = python::solveInterruptibly(problem, settings, stop.get());
          if (result.status == engine::Status::InvalidInput) throw std::invalid_argument(result.message);
          if (result.status == engine::Status::InternalError)
            throw std::runtime_error("fibtree internal error (please report): " + result.message);
          return python::toPython(problem, std::move(result));
        },
        py::arg("problem"), py::kw_only(), py::arg("planner") = "fibration-rrt", py::arg("tree") = "scenario",
        py::arg("time_limit") = 10.0, py::arg("seed") = 0, py::arg("threads") = 1, py::arg("range") = py::none(),
        py::arg("goal_bias") = py::none(), py::arg("goal_mode") = py::none(), py::arg("selector") = py::none(),
        py::arg("section_search") = py::none(), py::arg("deterministic") = false,
        py::arg("max_vertices") = py::none(), py::arg("max_memory_mb") = py::none(), py::arg("stop") = py::none(),
        "Plans with the GIL released. Ctrl-C cancels (KeyboardInterrupt); so does stop.request().");

  m.def("check",
        [](const engine::Problem& problem, const py::object& path, double resolution) {
          if (!(resolution > 0)) python::badInput("resolution", "must be > 0");
          const auto states = python::statesFrom(problem, path);
          py::gil_scoped_release release;
          return engine::checkPath(problem, states, resolution);
        },
        py::arg("problem"), py::arg("path"), py::arg("resolution") = 0.0001,
        "Re-validates a path (configurations or states) at `resolution` of each robot's extent");
}
