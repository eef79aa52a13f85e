#pragma once
// A poll that lets long collision and IK work end early once the caller wants to stop.
//
// Threading: a value; operator() calls the caller's function, which must be safe to call from
// whichever thread runs the check (the engine's stop token is).

namespace fibtree::collision {

/// Lets a long motion check or IK lift end early (a Reeds-Shepp or mesh segment, or ten IK
/// restarts, can take milliseconds). The collision module knows nothing of schedulers: the caller
/// hands in a poll function and its argument (the engine passes its stop token). Motion checks
/// poll it every kInterruptStride checked states, IK lifts before every restart after the first.
struct Interrupt {
  static constexpr int kInterruptStride = 32;
  bool (*requested)(const void* arg) = nullptr;
  const void* arg = nullptr;
  bool operator()() const { return requested != nullptr && requested(arg); }
};

}  // namespace fibtree::collision
