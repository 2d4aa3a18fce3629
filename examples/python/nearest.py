"""A nearest-suitable-task allocator written in Python (docs/python.md#writing-an-allocator-in-python).

Each decision, a robot pursues the nearest active task it suits and can still reach with its
remaining energy; ties go to the lower task number. It re-decides every cycle, so a task that
appears nearer pre-empts the current one.

    PYTHONPATH=build/python python3 examples/python/nearest.py data/verification/basic.txt
"""
import math
import sys

import dta


class Nearest(dta.Allocator):
    """The nearest active task the robot suits and can reach."""

    name = "nearest"

    def decide(self, view):
        x, y, energy = view.x, view.y, view.energy
        best, best_d = None, math.inf
        for t in view.active:
            if not t.suitable:
                continue
            d = math.hypot(t.x - x, t.y - y)
            if d <= energy and d < best_d:
                best, best_d = t.id, d
        return best


if __name__ == "__main__":
    for path in sys.argv[1:]:
        r = dta.run(dta.Scenario.load(path), allocator=Nearest())
        print(f"{r['scenario']}: {r['tasks_completed']:.0f} of {r['tasks']} tasks, "
              f"{r['messages']:.0f} messages, reactivity {r['reactivity']}")
