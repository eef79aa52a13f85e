#pragma once
// How the scheduler picks the next node to expand (paper, Sec. "Selection"). Kept apart from
// scheduler.hpp so that settings can name it without including TBB.
namespace fibtree::scheduler {

enum class Selector {
  Exponential,  ///< importance 1 / (|V|^(1/n) + 1): small trees of low dimension first
  Uniform,      ///< every selectable node alike
  LastNode,     ///< the last unsolved node (the root once its children are solved)
};

}  // namespace fibtree::scheduler
