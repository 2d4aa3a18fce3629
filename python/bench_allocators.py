"""Per-decision cost of allocators written in Python against the built-in path.

Runs generated scenarios three ways and prints decisions per second for each:
  uf (built-in)   the C++ utility robot; its decisions are counted on the Python twin below, whose
                  runs are identical (python/tests/test_allocators.py), so both make the same ones
  uf (Python)     examples/python/utility.py
  nearest         examples/python/nearest.py (its own decisions counted)
  idle            a Python allocator whose decide returns None at once: the view and the call
                  alone (robots never move, so its runs and decision counts are its own)
Timings are wall time of dta.run, best of --repeat passes, compared as ratios within one run.

    PYTHONPATH=build/python python3 python/bench_allocators.py [--tasks 10,25,50] [--robots 2,5,10]
        [--family ANY] [--count 3] [--seed 1] [--repeat 3]
"""
import argparse
import pathlib
import sys
import time

import dta

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "examples" / "python"))
from nearest import Nearest  # noqa: E402
from utility import Utility  # noqa: E402


class Idle(dta.Allocator):
    """Never pursues anything: what remains is the cost of the view and the call."""

    def decide(self, view):
        return None


def counted(allocator):
    """The allocator with a count of its decisions in `decisions`."""
    allocator.decisions = 0
    decide = allocator.decide

    def counting(view):
        allocator.decisions += 1
        return decide(view)

    allocator.decide = counting
    return allocator


def timed(scenarios, make, repeat):
    """(best wall seconds over `repeat` passes, decisions of the last pass or None)."""
    best, decisions = float("inf"), None
    for _ in range(repeat):
        total, decisions = 0.0, 0
        for s in scenarios:
            allocator = make()
            start = time.perf_counter()
            dta.run(s, allocator)
            total += time.perf_counter() - start
            if not isinstance(allocator, str):
                decisions += allocator.decisions
        best = min(best, total)
    return best, decisions


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", default="10,25,50")
    p.add_argument("--robots", default="2,5,10")
    p.add_argument("--family", default="ANY")
    p.add_argument("--count", type=int, default=3)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    tasks = [int(x) for x in a.tasks.split(",")]
    robots = [int(x) for x in a.robots.split(",")]
    scenarios = dta.generate(tasks, robots, a.family, count=a.count, seed=a.seed)
    print(f"{len(scenarios)} scenarios: family {a.family}, tasks {a.tasks}, robots {a.robots}, "
          f"{a.count} each, seed {a.seed}; best of {a.repeat}")
    uf_py_s, uf_decisions = timed(scenarios, lambda: counted(Utility()), a.repeat)
    uf_s, _ = timed(scenarios, lambda: "uf", a.repeat)
    near_s, near_decisions = timed(scenarios, lambda: counted(Nearest()), a.repeat)
    idle_s, idle_decisions = timed(scenarios, lambda: counted(Idle()), a.repeat)
    rows = [("uf (built-in)", uf_s, uf_decisions), ("uf (Python)", uf_py_s, uf_decisions),
            ("nearest (Python)", near_s, near_decisions), ("idle (Python)", idle_s, idle_decisions)]
    print(f"{'allocator':<18} {'decisions':>10} {'seconds':>9} {'decisions/s':>12} {'us/decision':>12} {'x built-in':>11}")
    base = uf_decisions / uf_s
    for name, seconds, decisions in rows:
        rate = decisions / seconds
        print(f"{name:<18} {decisions:>10} {seconds:>9.3f} {rate:>12.0f} {1e6 / rate:>12.2f} {base / rate:>11.1f}")


if __name__ == "__main__":
    main()
