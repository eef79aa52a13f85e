"""The Python module: load, solve, check, arrays, the GIL, Ctrl-C and bad input.

Run through ctest (Python.Bindings), or: PYTHONPATH=build/python /usr/bin/python3 -m pytest python/tests
"""
import _thread
import threading
import time

import numpy as np
import pytest

import fibtree

# A disk whose goal is walled in: only a stop (time limit, cancel) ends a solve on it.
WALLED_IN = """name: WalledIn
obstacles:
  N: {type: box, position: [3, 1.5, 0], size: [3, 0.4, 1]}
  S: {type: box, position: [3, -1.5, 0], size: [3, 0.4, 1]}
  E: {type: box, position: [4.7, 0, 0], size: [0.4, 3.4, 1]}
  W: {type: box, position: [1.3, 0, 0], size: [0.4, 3.4, 1]}
robots:
  D: {name: DiskRobot, radius: 0.3, lower_limits: [-5, -5], upper_limits: [5, 5], root: True}
problem:
  start: {type: joint, config: [-3, 0]}
  goal: {type: joint, config: [3, 0]}
"""


@pytest.fixture(scope="module")
def multi_disks():
    return fibtree.load("multi-disks")


# The solves below test the bindings, not the search: three disks, which decomposition solves on
# every seed in milliseconds (60 of 60 seeds at 1 and 2 threads, 2026-12-15). Eight disks have
# seeds that take minutes (the heavy tail of decomposition trees).
@pytest.fixture(scope="module")
def three_disks():
    return fibtree.load("disks-on-square")


@pytest.fixture
def walled_in(tmp_path):
    path = tmp_path / "walled-in.yaml"
    path.write_text(WALLED_IN)
    return fibtree.load(str(path))


def test_load_a_built_in_scenario(multi_disks):
    assert "multi-disks" in fibtree.catalogue()
    assert multi_disks.dof == 2 * len(multi_disks.robots)
    assert all(kind == "DiskRobot" for _, kind in multi_disks.robots)
    assert multi_disks.start.shape == (multi_disks.dof,)
    assert multi_disks.goal.dtype == np.float64


def test_solve_returns_a_path_that_checks(three_disks):
    r = fibtree.solve(three_disks, tree="decomposition", threads=2, time_limit=10, seed=1)
    assert r.status == fibtree.Status.Exact, r
    assert r.solved
    assert isinstance(r.path, np.ndarray)
    assert r.path.dtype == np.float64
    assert r.path.ndim == 2 and r.path.shape[1] == three_disks.dof and r.path.shape[0] >= 2
    np.testing.assert_allclose(r.path[0], three_disks.start, atol=1e-9)
    assert fibtree.check(three_disks, r.path), fibtree.check(three_disks, r.path).reason
    assert fibtree.check(three_disks, r.states)
    # Per-node statistics: the root plus one node per robot for a decomposition.
    assert len(r.nodes) == 1 + len(three_disks.robots)
    # Every vertex is in a tree node or in a node of the prioritized fallback chain (if it ran).
    assert sum(n.vertices for n in r.nodes) + sum(n.vertices for n in r.fallback_nodes) == r.vertices
    assert all(n.dimension > 0 for n in r.nodes)
    # The root solved it, or (free-running, 2 threads) the prioritized fallback chain over the
    # same leaves did first: then the chain's top node (every robot) holds the solution.
    solver = r.fallback_nodes[0] if r.solved_by_fallback else r.nodes[0]
    assert solver.dimension == three_disks.dof and solver.first_solution_s >= 0, (r.solved_by_fallback, solver)


def test_path_is_a_view_not_a_copy(three_disks):
    r = fibtree.solve(three_disks, tree="decomposition", threads=2, time_limit=10, seed=1)
    a, b = r.path, r.path
    assert not a.flags.owndata and a.base is not None
    assert np.shares_memory(a, b)  # both view the result's own buffer
    assert not a.flags.writeable
    assert a.flags.c_contiguous


def test_check_rejects_a_path_through_an_obstacle(walled_in):
    # Straight from the start into the walled-in goal.
    path = np.array([walled_in.start, walled_in.goal])
    result = fibtree.check(walled_in, path)
    assert not result
    assert result.reason


def test_the_gil_is_released_during_a_solve(walled_in):
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    start = time.monotonic()
    r = fibtree.solve(walled_in, time_limit=0.5, seed=2)
    end = time.monotonic()
    done.set()
    counter.join()
    assert r.status in (fibtree.Status.Timeout, fibtree.Status.Approximate)
    during = [t for t in ticks if start < t < end]
    # A thread starved of the GIL would tick a handful of times (at the 10 ms poll), not ~hundreds.
    assert len(during) > 50, len(during)


def test_keyboard_interrupt_cancels_a_solve(walled_in):
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        fibtree.solve(walled_in, time_limit=120, threads=2, seed=3)
    timer.join()
    assert time.monotonic() - start < 60  # the interrupt, not the time limit, ended it


def test_a_stop_token_cancels_from_another_thread(walled_in):
    stop = fibtree.StopToken()
    threading.Timer(0.2, stop.request).start()
    r = fibtree.solve(walled_in, time_limit=120, seed=4, stop=stop)
    assert r.status == fibtree.Status.Cancelled
    assert stop.requested


def test_a_reused_problem_solves_concurrently(three_disks):
    results = [None, None]

    def run(k):
        results[k] = fibtree.solve(three_disks, tree="decomposition", time_limit=10, seed=k + 1)

    threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(r.solved and fibtree.check(three_disks, r.path) for r in results)


@pytest.mark.parametrize("kwargs, field", [
    ({"tree": "bushy"}, "tree"),
    ({"planner": "rrt-star"}, "planner"),
    ({"threads": 0}, "threads"),
    ({"time_limit": -1}, "time_limit"),
    ({"goal_bias": 2.0}, "goal_bias"),
    ({"range": 0.0}, "range"),
    ({"selector": "random"}, "selector"),
    ({"goal_mode": "sideways"}, "goal_mode"),
])
def test_bad_settings_raise_naming_the_field(multi_disks, kwargs, field):
    with pytest.raises(fibtree.InputError, match=f"^{field}: "):
        fibtree.solve(multi_disks, **kwargs)
    with pytest.raises(ValueError):  # InputError is a ValueError
        fibtree.solve(multi_disks, **kwargs)


def test_bad_scenarios_raise_naming_the_file_and_field(tmp_path):
    with pytest.raises(fibtree.InputError, match="no-such-scenario"):
        fibtree.load("no-such-scenario")
    broken = tmp_path / "broken.yaml"
    broken.write_text(WALLED_IN.replace("radius: 0.3", "radius: -0.3"))
    with pytest.raises(fibtree.InputError, match=r"broken\.yaml: .*radius"):
        fibtree.load(str(broken))


def test_bad_paths_raise_naming_the_field(multi_disks):
    with pytest.raises(fibtree.InputError, match="^path: "):
        fibtree.check(multi_disks, np.zeros((3, multi_disks.dof + 1)))
    with pytest.raises(fibtree.InputError, match="^path: "):
        fibtree.check(multi_disks, np.zeros(multi_disks.dof))
    with pytest.raises(fibtree.InputError, match="^path: "):
        fibtree.check(multi_disks, [["a", "b"]])
