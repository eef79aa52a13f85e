#pragma once
// Scenario files (YAML, in the layout of the original front-end: world, obstacles, robots,
// projections, problem, planner_settings) into engine::Problem values.
//
// Threading: loading is a pure function of its inputs; call it from any thread.
#include <stdexcept>
#include <string>
#include <vector>

#include "fibtree/engine/problem.hpp"

namespace fibtree::scenarios {

/// Bad scenario input. what() reads "FILE: FIELD: message" so that one line names both.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, std::string field, const std::string& message);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
};

struct LoadOptions {
  /// Folder that relative `filename` / `urdf_filename` entries resolve against. Empty: the first
  /// folder above the scenario's own that holds the file (in the original layout,
  /// data/scenarios/<set>/x.yaml names files relative to data/).
  std::string data_dir;
};

/// Loads a scenario file.
engine::Problem loadFile(const std::string& path, const LoadOptions& options = {});
/// Loads scenario text; `source` names it in messages.
engine::Problem loadText(const std::string& yaml, const std::string& source, const LoadOptions& options = {});

struct CatalogueEntry {
  std::string name;  ///< e.g. "disks-in-crossing"
  std::string path;  ///< file in the catalogue folder
};

/// The built-in scenarios shipped with fibtree.
std::vector<CatalogueEntry> catalogue();
/// The folder holding them: the environment variable FIBTREE_SCENARIO_DIR if set; else the
/// installed catalogue (share/fibtree/scenarios of the prefix the library or program runs from);
/// else the source tree's (a build tree).
std::string catalogueDir();
/// A built-in name or a path to a file; throws ScenarioError when it is neither.
std::string resolve(const std::string& name_or_path);

}  // namespace fibtree::scenarios
