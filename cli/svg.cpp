#include "svg.hpp"

#include <stdexcept>

namespace fibtree::cli {

void writeSceneSvg(const engine::Problem&, const engine::Result&, const std::string& path) {
  throw std::runtime_error(path + ": SVG output is not built yet");
}

}  // namespace fibtree::cli
