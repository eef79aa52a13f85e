#pragma once
// fibtree's error tiers below user input (user input throws errors that name the field):
//   FIBTREE_ASSERT(cond, msg)  a developer's assumption; checked in Debug and sanitizer builds
//                              (no NDEBUG) or with FIBTREE_ASSERTIONS defined, free otherwise;
//                              a failure prints where and aborts.
//   FIBTREE_DEMAND(cond, msg)  an invariant worth its check in every build; a failure throws
//                              fibtree::InternalError, which solve() reports as Status::InternalError.
// In the bottom module so that every module can use them.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace fibtree {

/// A broken invariant inside fibtree: a bug, never the caller's input.
struct InternalError : std::logic_error {
  using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] inline void assertionFailed(const char* condition, const char* message, const char* file, int line) {
  std::fprintf(stderr, "fibtree: assertion failed at %s:%d: %s (%s)\n", file, line, message, condition);
  std::abort();
}
[[noreturn]] inline void demandFailed(const char* condition, const char* message, const char* file, int line) {
  throw InternalError(std::string(message) + " (" + condition + " at " + file + ":" + std::to_string(line) + ")");
}
}  // namespace detail

}  // namespace fibtree

#if !defined(NDEBUG) || defined(FIBTREE_ASSERTIONS)
#define FIBTREE_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0) : ::fibtree::detail::assertionFailed(#condition, message, __FILE__, __LINE__))
#else
#define FIBTREE_ASSERT(condition, message) static_cast<void>(0)
#endif

#define FIBTREE_DEMAND(condition, message) \
  ((condition) ? static_cast<void>(0) : ::fibtree::detail::demandFailed(#condition, message, __FILE__, __LINE__))
