#include "bench.hpp"

#include <iostream>

namespace fibtree::cli {

int runBench(const BenchOptions&) {
  std::cerr << "fibtree: bench is not built yet\n";
  return 2;
}

}  // namespace fibtree::cli
