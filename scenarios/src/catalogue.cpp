#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "fibtree/scenarios/loader.hpp"

namespace fibtree::scenarios {

namespace fs = std::filesystem;

std::string catalogueDir() {
  if (const char* env = std::getenv("FIBTREE_SCENARIO_DIR"); env && *env) return env;
  return FIBTREE_SCENARIO_DIR;
}

std::vector<CatalogueEntry> catalogue() {
  std::vector<CatalogueEntry> entries;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(catalogueDir(), ec))
    if (f.path().extension() == ".yaml") entries.push_back({f.path().stem().string(), f.path().string()});
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return entries;
}

std::string resolve(const std::string& name_or_path) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  for (const auto& e : catalogue())
    if (e.name == name_or_path) return e.path;
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml"))
    throw ScenarioError(name_or_path, "(file)", "no such scenario file");
  throw ScenarioError(name_or_path, "(scenario)", "not a built-in scenario (see 'fibtree list') nor a file");
}

}  // namespace fibtree::scenarios
