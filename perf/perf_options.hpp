#pragma once
// Command-line options shared by the perf programs: "--name value" and "--flag", with values
// parsed strictly (a typo such as "--runs 2O" is an error, not 2).
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fibtree/engine/planner.hpp"

namespace fibtree::perf {

struct Options {
  std::map<std::string, std::function<bool(const char*)>> values;  ///< false: a bad value
  std::map<std::string, bool*> flags;
};

/// Reads argv[first..]; false on an unknown option or a missing or bad value.
inline bool parseOptions(int argc, char** argv, int first, const Options& options) {
  for (int i = first; i < argc; ++i) {
    const std::string name = argv[i];
    if (const auto flag = options.flags.find(name); flag != options.flags.end()) {
      *flag->second = true;
    } else if (const auto value = options.values.find(name); value != options.values.end() && i + 1 < argc) {
      if (!value->second(argv[++i])) return false;
    } else {
      return false;
    }
  }
  return true;
}

inline std::function<bool(const char*)> intInto(int& out) {
  return [&out](const char* text) {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    out = static_cast<int>(v);
    return *text != '\0' && *end == '\0';
  };
}

inline std::function<bool(const char*)> doubleInto(double& out) {
  return [&out](const char* text) {
    char* end = nullptr;
    out = std::strtod(text, &end);
    return *text != '\0' && *end == '\0';
  };
}

/// Comma-separated integers ("1,2").
inline std::function<bool(const char*)> intsInto(std::vector<int>& out) {
  return [&out](const char* text) {
    out.clear();
    std::string item;
    for (const char* p = text;; ++p) {
      if (*p == ',' || *p == '\0') {
        int v = 0;
        if (!intInto(v)(item.c_str())) return false;
        out.push_back(v);
        item.clear();
        if (*p == '\0') return true;
      } else {
        item += *p;
      }
    }
  };
}

inline std::function<bool(const char*)> treeInto(engine::TreeChoice& out) {
  return [&out](const char* text) {
    const auto tree = engine::parseTreeChoice(text);
    if (tree) out = *tree;
    return tree.has_value();
  };
}

}  // namespace fibtree::perf
