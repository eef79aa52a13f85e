#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "fibtree/scenarios/loader.hpp"

namespace fibtree::scenarios {

namespace fs = std::filesystem;

namespace {

// The file this code was loaded from: the shared library, or the program it is linked into.
fs::path loadedFrom() {
  Dl_info info{};
  link_map* object = nullptr;
  std::error_code ec;
  // The main program's link map has an empty name (dli_fname would be argv[0], maybe relative).
  if (dladdr1(reinterpret_cast<void*>(&loadedFrom), &info, reinterpret_cast<void**>(&object), RTLD_DL_LINKMAP) != 0 &&
      object && object->l_name && *object->l_name) {
    const fs::path file = fs::canonical(object->l_name, ec);
    if (!ec) return file;
  }
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : program;
}

}  // namespace

std::string catalogueDir() {
  if (const char* env = std::getenv("FIBTREE_SCENARIO_DIR"); env && *env) return env;
  // Installed: share/fibtree/scenarios of the prefix whose lib/, bin/ or Python package this code
  // runs from, wherever the prefix moved.
  const fs::path here = loadedFrom().parent_path();
  std::error_code ec;
  if (!here.empty())
    for (const char* relative : {FIBTREE_SCENARIO_DIR_FROM_LIB, FIBTREE_SCENARIO_DIR_FROM_BIN, FIBTREE_SCENARIO_DIR_FROM_PYTHON}) {
      const fs::path dir = (here / relative).lexically_normal();
      if (fs::is_directory(dir, ec)) return dir.string();
    }
  return FIBTREE_SCENARIO_DIR;  // build tree: the source tree's catalogue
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
