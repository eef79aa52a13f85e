"""fibtree: multi-robot motion planning with fibration trees.

    import fibtree
    p = fibtree.load("multi-disks")
    r = fibtree.solve(p, tree="decomposition", threads=2, time_limit=10, seed=1)
    r.status, r.path            # fibtree.Status.Exact, (N, dof) float64 array
    fibtree.check(p, r.path)    # re-validated at 10x the planner's resolution

solve() releases the GIL and returns early on Ctrl-C (KeyboardInterrupt) or when a StopToken
passed as `stop` is requested from another thread.
"""
from ._fibtree import (CheckResult, InputError, NodeStats, Problem, Result, Status, StopToken,
                       catalogue, catalogue_dir, check, load, solve)

__all__ = ["CheckResult", "InputError", "NodeStats", "Problem", "Result", "Status", "StopToken",
           "catalogue", "catalogue_dir", "check", "load", "solve"]
