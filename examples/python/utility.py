"""The study's utility-function allocator (UF) re-written in Python: docs/model.md#utility-function
for the utility U(a,t), docs/model.md#utility-robot-uf for the choice. Its runs equal the
built-in `uf` allocator's, metric for metric (python/tests/test_allocators.py checks it).

    PYTHONPATH=build/python python3 examples/python/utility.py data/verification/*.txt
"""
import math
import sys

import dta

TIE = 1e-12  # utilities within this of each other are equal (docs/model.md#utility-function)


class Utility(dta.Allocator):
    """Every cycle, the known active task of highest U > 0; ties to the lower task number."""

    name = "uf-python"

    def start(self, run):
        o = run.options
        self.w_d, self.w_p, self.w_s, self.w_r = o.weights
        self.d_max, self.m, self.s = o.d_max, o.m, o.s
        self.linear = o.proximity == "linear"
        self.S = run.suitability.tolist()
        self.r = run.rarity.tolist()
        self.static = {}  # (robot bits, task bits, priority) -> w_p P + w_s S + w_r R, or None

    def proximity(self, d):
        if self.linear:
            return max(0.0, 1.0 - d / self.d_max)
        return 1.0 / (1.0 + math.exp(-(2.0 / self.s) * ((self.d_max - d) - self.m)))

    def static_part(self, robot, task, priority):
        """w_p P + w_s S + w_r R, or None when the robot does not suit the task (S <= 0)."""
        key = (robot, task, priority)
        if key in self.static:
            return self.static[key]
        have = [c for c in range(7) if robot >> c & 1]
        need = [k for k in range(7) if task >> k & 1]
        value = None
        if have and need:
            worst, rarity_sum = math.inf, 0.0
            for k in need:
                # the robot's best capability for k, ties to the lower rarity
                best_s, used_r = None, 0.0
                for c in have:
                    s, r = self.S[c][k], self.r[c]
                    if best_s is None or s > best_s or (s == best_s and r < used_r):
                        best_s, used_r = s, r
                worst = min(worst, best_s)
                rarity_sum += used_r
                if best_s <= -1.0:
                    worst = -1.0
                    break
            if worst > 0.0:
                value = self.w_p * (1.0 / priority) + self.w_s * worst + self.w_r * (rarity_sum / len(need))
        self.static[key] = value
        return value

    def decide(self, view):
        x, y, energy, robot = view.x, view.y, view.energy, view.capabilities
        best, best_u = None, 0.0
        for t in view.active:
            static = self.static_part(robot, t.capabilities, t.priority)
            if static is None:
                continue
            dx, dy = t.x - x, t.y - y
            d = math.sqrt(dx * dx + dy * dy)
            if not (d <= self.d_max and d <= energy):
                continue
            u = self.w_d * self.proximity(d) + static
            if (u > best_u + TIE) if best is not None else (u > 0.0):
                best, best_u = t.id, u
        return best

if __name__ == "__main__":
    for path in sys.argv[1:]:
        s = dta.Scenario.load(path)
        mine, built_in = dta.run(s, allocator=Utility()), dta.run(s, "uf")
        same = all(mine[c] == built_in[c] for c in dta.run_columns()[2:])
        print(f"{s.name}: {mine['tasks_completed']:.0f} tasks completed, {'same as' if same else 'DIFFERS from'} uf")
