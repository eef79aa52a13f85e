#include "run_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "output_error.hpp"
#include "stats.hpp"
#include "success_graph.hpp"

namespace fibtree::cli {
namespace {

constexpr const char* kColumns[] = {"job",        "jobs",        "group",        "scenario",   "planner",
                                    "threads",    "run",         "seed",         "time_limit_s", "solved",
                                    "outcome",    "status",      "time_s",       "iterations", "vertices",
                                    "collision_checks", "path_states", "path_length", "goal_distance", "range",
                                    "goal_bias",  "path_correct", "raw_path_length", "simplify_time_s", "message"};
constexpr std::size_t kColumnCount = sizeof kColumns / sizeof kColumns[0];

std::string number(double v) {
  if (!std::isfinite(v)) return v != v ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string quoted(const std::string& v) {
  if (v.find_first_of(",\"\n\r") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
      else if (c == '"') in_quotes = false;
      else fields.back() += c;
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  if (in_quotes) throw std::invalid_argument("unterminated quoted field");
  return fields;
}

template <class T>
T parseNumber(const std::string& text, const char* column) {
  std::istringstream in(text);
  T v{};
  if constexpr (std::is_floating_point_v<T>) {
    if (text == "inf") return HUGE_VAL;
    if (text == "nan") return std::nan("");
  }
  if (!(in >> v) || !in.eof()) throw std::invalid_argument(std::string("column '") + column + "': '" + text + "' is not a number");
  return v;
}

/// Linear interpolation between order statistics ("type 7"); +inf entries stay +inf.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double frac = pos - static_cast<double>(i);
  if (frac == 0.0 || i + 1 >= v.size()) return v[i];
  if (std::isinf(v[i + 1])) return HUGE_VAL;
  return v[i] + frac * (v[i + 1] - v[i]);
}

std::string seconds(double v) {
  if (std::isinf(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// A median path length; "-" without solved runs.
std::string length(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The rows of one group and planner, in job order, and the groups in order of their first job.
struct Block {
  std::string planner;
  std::vector<const RunRow*> runs;
};
struct Group {
  std::string name;
  std::vector<Block> planners;
  double max_limit_s = 0.0;
};
std::vector<Group> grouped(const std::vector<RunRow>& rows) {
  std::vector<const RunRow*> order;
  for (const auto& r : rows) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](const RunRow* a, const RunRow* b) { return a->job < b->job; });
  std::vector<Group> groups;
  for (const RunRow* r : order) {
    auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) { return x.name == r->group; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{r->group, {}, 0.0});
    auto b = std::find_if(g->planners.begin(), g->planners.end(), [&](const Block& x) { return x.planner == r->planner; });
    if (b == g->planners.end()) b = g->planners.insert(g->planners.end(), Block{r->planner, {}});
    b->runs.push_back(r);
    g->max_limit_s = std::max(g->max_limit_s, r->time_limit_s);
  }
  return groups;
}

std::string fileSafe(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s.empty() ? "group" : s;
}

}  // namespace

void writeRunHeader(std::ostream& out) {
  for (std::size_t i = 0; i < kColumnCount; ++i) out << (i ? "," : "") << kColumns[i];
  out << "\n";
}

void writeRun(std::ostream& out, const RunRow& r) {
  out << r.job << "," << r.jobs << "," << quoted(r.group) << "," << quoted(r.scenario) << "," << quoted(r.planner) << ","
      << r.threads << "," << r.run << "," << r.seed << "," << number(r.time_limit_s) << "," << (r.solved() ? 1 : 0) << ","
      << quoted(r.outcome) << "," << quoted(r.status) << "," << number(r.time_s) << "," << r.iterations << ","
      << r.vertices << "," << r.collision_checks << "," << r.path_states << "," << number(r.path_length) << ","
      << number(r.goal_distance) << "," << number(r.range) << "," << number(r.goal_bias) << ","
      << (r.path_correct ? 1 : 0) << "," << number(r.raw_path_length) << "," << number(r.simplify_time_s) << ","
      << quoted(r.message) << "\n";
}

RunRow parseRun(const std::string& line) {
  const std::vector<std::string> f = splitCsv(line);
  if (f.size() != kColumnCount)
    throw std::invalid_argument(std::to_string(f.size()) + " fields, expected " + std::to_string(kColumnCount));
  if (f[0] == kColumns[0]) throw std::invalid_argument("a header line where a run was expected");
  RunRow r;
  std::size_t i = 0;
  r.job = parseNumber<std::size_t>(f[i], kColumns[i]), ++i;
  r.jobs = parseNumber<std::size_t>(f[i], kColumns[i]), ++i;
  r.group = f[i++];
  r.scenario = f[i++];
  r.planner = f[i++];
  r.threads = parseNumber<int>(f[i], kColumns[i]), ++i;
  r.run = parseNumber<int>(f[i], kColumns[i]), ++i;
  r.seed = parseNumber<std::uint64_t>(f[i], kColumns[i]), ++i;
  r.time_limit_s = parseNumber<double>(f[i], kColumns[i]), ++i;
  const int solved = parseNumber<int>(f[i], kColumns[i]);
  ++i;
  r.outcome = f[i++];
  if (solved != (r.outcome == "solved" ? 1 : 0)) throw std::invalid_argument("column 'solved' disagrees with 'outcome'");
  r.status = f[i++];
  r.time_s = parseNumber<double>(f[i], kColumns[i]), ++i;
  r.iterations = parseNumber<std::uint64_t>(f[i], kColumns[i]), ++i;
  r.vertices = parseNumber<std::uint64_t>(f[i], kColumns[i]), ++i;
  r.collision_checks = parseNumber<std::uint64_t>(f[i], kColumns[i]), ++i;
  r.path_states = parseNumber<std::size_t>(f[i], kColumns[i]), ++i;
  r.path_length = parseNumber<double>(f[i], kColumns[i]), ++i;
  r.goal_distance = parseNumber<double>(f[i], kColumns[i]), ++i;
  r.range = parseNumber<double>(f[i], kColumns[i]), ++i;
  r.goal_bias = parseNumber<double>(f[i], kColumns[i]), ++i;
  r.path_correct = parseNumber<int>(f[i], kColumns[i]) != 0, ++i;
  r.raw_path_length = parseNumber<double>(f[i], kColumns[i]), ++i;
  r.simplify_time_s = parseNumber<double>(f[i], kColumns[i]), ++i;
  r.message = f[i++];
  return r;
}

std::vector<RunRow> readRuns(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the run table");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty (no header line)");
  std::ostringstream header;
  writeRunHeader(header);
  if (line + "\n" != header.str()) throw std::runtime_error(path + ": line 1: not a fibtree bench run table (header differs)");
  std::vector<RunRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    // A quoted field may hold newlines: a record ends where its quotes balance.
    const int first = n;
    std::string more;
    while (std::count(line.begin(), line.end(), '"') % 2 != 0 && std::getline(in, more)) line += "\n" + more, ++n;
    try {
      rows.push_back(parseRun(line));
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": line " + std::to_string(first) + ": " + e.what());
    }
  }
  return rows;
}

std::vector<RunRow> mergeRuns(std::vector<std::vector<RunRow>> parts, const std::vector<std::string>& sources) {
  std::map<std::size_t, std::size_t> seen;  // job -> part
  std::vector<RunRow> all;
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (RunRow& r : parts[p]) {
      const auto [it, fresh] = seen.emplace(r.job, p);
      if (!fresh)
        throw std::runtime_error("run " + std::to_string(r.job) + " appears in " + sources.at(it->second) + " and in " +
                                 sources.at(p) + " (overlapping shards?)");
      all.push_back(std::move(r));
    }
  std::sort(all.begin(), all.end(), [](const RunRow& a, const RunRow& b) { return a.job < b.job; });
  return all;
}

std::string summaryTable(const std::vector<RunRow>& rows) {
  std::ostringstream s;
  for (const Group& g : grouped(rows)) {
    std::size_t most = 0;
    for (const Block& b : g.planners) most = std::max(most, b.runs.size());
    s << g.name << " (" << most << " runs per planner, time limit " << seconds(g.max_limit_s) << " s)\n";
    char line[512];
    std::snprintf(line, sizeof line, "  %-48s %8s %16s %9s %9s %9s %9s %9s %9s %9s  %s\n", "planner", "solved",
                  "95% CI (Wilson)", "median s", "q1 s", "q3 s", "p90 s", "max s", "raw len", "length", "failures; settings");
    s << line;
    for (const Block& b : g.planners) {
      int solved = 0;
      std::vector<double> times, raw_lengths, lengths;
      std::map<std::string, int> failures;
      double limit = 0.0;
      for (const RunRow* r : b.runs) {
        limit = std::max(limit, r->time_limit_s);
        if (r->solved()) {
          ++solved;
          times.push_back(r->time_s);
          raw_lengths.push_back(r->raw_path_length);
          lengths.push_back(r->path_length);
        } else {
          ++failures[r->outcome];
          times.push_back(HUGE_VAL);
        }
      }
      const int n = static_cast<int>(b.runs.size());
      const RateInterval ci = wilsonInterval(solved, n);
      std::string why;
      for (const auto& [kind, count] : failures) why += (why.empty() ? "" : ", ") + kind + " " + std::to_string(count);
      char cell[64], interval[64];
      std::snprintf(cell, sizeof cell, "%d/%d", solved, n);
      std::snprintf(interval, sizeof interval, "[%.2f, %.2f]", ci.low, ci.high);
      // The settings the runs used (the same for every run of a planner unless a run failed early).
      std::string used;
      for (const RunRow* r : b.runs)
        if (r->range > 0.0) {
          char text[96];
          std::snprintf(text, sizeof text, "range %.3g, goal bias %.3g", r->range, r->goal_bias);
          used = text;
          break;
        }
      std::snprintf(line, sizeof line, "  %-48s %8s %16s %9s %9s %9s %9s %9s %9s %9s  %s%s%s\n", b.planner.c_str(), cell,
                    interval, seconds(quantile(times, 0.5)).c_str(), seconds(quantile(times, 0.25)).c_str(),
                    seconds(quantile(times, 0.75)).c_str(), seconds(quantile(times, 0.9)).c_str(),
                    seconds(quantile(times, 1.0)).c_str(), length(quantile(raw_lengths, 0.5)).c_str(),
                    length(quantile(lengths, 0.5)).c_str(), why.empty() ? "-" : why.c_str(), used.empty() ? "" : "; ",
                    used.c_str());
      s << line;
    }
  }
  return s.str();
}

void writeSummary(const std::vector<RunRow>& rows, const std::string& note, const std::string& dir) {
  const std::filesystem::path out(dir);
  {
    std::ofstream f(out / "summary.txt");
    f << note << summaryTable(rows);
    if (!f.flush()) throw OutputError((out / "summary.txt").string() + ": cannot write the summary");
  }
  for (const Group& g : grouped(rows)) {
    std::vector<SuccessCurve> curves;
    int runs = 0;
    for (const Block& b : g.planners) {
      SuccessCurve c{b.planner, {}, static_cast<int>(b.runs.size())};
      for (const RunRow* r : b.runs)
        if (r->solved()) c.solve_times.push_back(r->time_s);
      runs = std::max(runs, c.runs);
      curves.push_back(std::move(c));
    }
    SuccessGraphOptions graph;
    graph.title = g.name + ": success over time (" + std::to_string(runs) + " runs per planner)";
    graph.max_time_s = g.max_limit_s;
    writeSuccessGraph(curves, graph, (out / (fileSafe(g.name) + "-success.svg")).string());
  }
}

}  // namespace fibtree::cli
