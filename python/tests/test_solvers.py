"""The solvers in Python against `dta solve kp|mkp|lap` on instance files of `dta instance
generate` (docs/solvers.md#instance-files), and their bad-input errors."""
import json
import math

import numpy as np
import pytest

import dta
from conftest import cli_error, run_cli


def read_instance(path):
    """The records of an instance file: lists of tokens, comments and blank lines skipped."""
    lines = []
    for line in open(path):
        s = line.strip()
        if s and not s.startswith("#"):
            lines.append(s.split())
    return lines


def knapsack_arrays(path):
    lines = read_instance(path)
    n, m = map(int, lines[0])
    items = np.array([[int(v) for v in lines[1 + i]] for i in range(n)], dtype=np.int64).reshape(n, 2)
    capacities = np.array([int(v) for v in lines[1 + n]], dtype=np.int64)
    allowed = None
    rest = lines[2 + n:]
    if rest:
        allowed = np.zeros((n, m), dtype=bool)
        restricted = set()
        for rec in rest:
            assert rec[0] == "allow"
            i = int(rec[1].rstrip(":"))
            restricted.add(i)
            for j in rec[2:]:
                allowed[i, int(j)] = True
        for i in range(n):
            if i not in restricted:
                allowed[i, :] = True
    return items[:, 0], items[:, 1], capacities, allowed


def lap_arrays(path):
    lines = read_instance(path)
    rows, cols = map(int, lines[0])
    cost = np.zeros((rows, cols))
    forbidden = np.zeros((rows, cols), dtype=bool)
    for r in range(rows):
        for c, v in enumerate(lines[1 + r]):
            if v == "x":
                forbidden[r, c] = True
            else:
                cost[r, c] = float(v)
    return cost, forbidden


def same_as_json(expected, got, solution):
    assert got["problem"] == expected["problem"]
    assert got["status"] == expected["status"]
    assert got["value"] == expected["value"] and got["bound"] == expected["bound"]
    assert isinstance(got[solution], np.ndarray) and got[solution].dtype == np.int64
    assert got[solution].tolist() == expected[solution]
    if "nodes" in expected:
        assert got["nodes"] == expected["nodes"]


@pytest.mark.parametrize("cls,seed", [("unc", 1), ("wcor", 2), ("scor", 3), ("iscor", 4), ("ss", 5)])
def test_knapsack_is_dta_solve_kp(scratch, cls, seed):
    f = scratch / f"{cls}.kp"
    run_cli("instance", "generate", "--problem", "kp", "--class", cls, "--n", 60, "--range", 1000, "--seed", seed,
            "--out", f)
    _, out, _ = run_cli("solve", "kp", f, "--format", "json")
    p, w, c, _ = knapsack_arrays(f)
    got = dta.knapsack(p, w, int(c[0]))
    same_as_json(json.loads(out), got, "selected")
    assert got["value"] == int(p[got["selected"]].sum()) and int(w[got["selected"]].sum()) <= c[0]
    # lists work as well as arrays
    assert dta.knapsack(p.tolist(), w.tolist(), int(c[0]))["value"] == got["value"]


@pytest.mark.parametrize("cls,caps,allow,seed", [("unc", "sim", 1.0, 1), ("wcor", "dis", 0.7, 2), ("iscor", "dis", 1.0, 3),
                                                 ("scor", "sim", 0.5, 4)])
def test_multiple_knapsack_is_dta_solve_mkp(scratch, cls, caps, allow, seed):
    f = scratch / f"{cls}.mkp"
    run_cli("instance", "generate", "--problem", "mkp", "--class", cls, "--capacities", caps, "--n", 25, "--m", 4,
            "--range", 100, "--allow-probability", allow, "--seed", seed, "--out", f)
    _, out, _ = run_cli("solve", "mkp", f, "--format", "json")
    p, w, c, allowed = knapsack_arrays(f)
    got = dta.multiple_knapsack(p, w, c, allowed)
    same_as_json(json.loads(out), got, "assignment")


def test_knapsack_limits_give_a_bound(scratch):
    f = scratch / "big.kp"
    run_cli("instance", "generate", "--problem", "kp", "--class", "scor", "--n", 2000, "--range", 100000, "--seed", 9,
            "--out", f)
    _, out, _ = run_cli("solve", "kp", f, "--format", "json", "--node-limit", 50)
    p, w, c, _ = knapsack_arrays(f)
    got = dta.knapsack(p, w, int(c[0]), node_limit=50)
    same_as_json(json.loads(out), got, "selected")
    assert got["bound"] >= got["value"]


@pytest.mark.parametrize("rows,cols,costs,maximize,seed", [(8, 8, "int", False, 1), (6, 11, "real", True, 2),
                                                           (12, 5, "real", False, 3), (30, 30, "real", False, 4)])
def test_linear_assignment_is_dta_solve_lap(scratch, rows, cols, costs, maximize, seed):
    f = scratch / "a.lap"
    run_cli("instance", "generate", "--problem", "lap", "--n", rows, "--m", cols, "--costs", costs, "--seed", seed,
            "--out", f)
    args = ["solve", "lap", f, "--format", "json"] + (["--maximize"] if maximize else [])
    _, out, _ = run_cli(*args)
    cost, forbidden = lap_arrays(f)
    got = dta.linear_assignment(cost, forbidden if forbidden.any() else None, maximize=maximize)
    same_as_json(json.loads(out), got, "assignment")


def test_linear_assignment_forbidden_pairs(scratch):
    cost = np.array([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [3.0, 6.0, 9.0]])
    forbidden = np.array([[True, False, False], [False, True, False], [False, False, True]])
    f = scratch / "f.lap"
    f.write_text("3 3\nx 2 3\n2 x 6\n3 6 x\n")
    _, out, _ = run_cli("solve", "lap", f, "--format", "json")
    same_as_json(json.loads(out), dta.linear_assignment(cost, forbidden), "assignment")
    r = dta.linear_assignment(np.ones((2, 2)), np.ones((2, 2), dtype=bool))
    assert r["status"] == "infeasible" and r["value"] is None and r["bound"] is None
    f.write_text("2 2\nx x\nx x\n")
    _, out, _ = run_cli("solve", "lap", f, "--format", "json")
    assert json.loads(out)["status"] == "infeasible"


def test_bad_input_raises_never_crashes():
    with pytest.raises(TypeError):
        dta.knapsack(np.array([1.5, 2.0]), [1, 2], 3)
    with pytest.raises(TypeError):
        dta.knapsack(["a", "b"], [1, 2], 3)
    with pytest.raises(ValueError):
        dta.knapsack(np.ones((2, 2), dtype=np.int64), [1, 2], 3)
    with pytest.raises(ValueError) as e:
        dta.knapsack([1, 2], [1, 2, 3], 3)
    assert "profits" in str(e.value)
    with pytest.raises(ValueError) as e:
        dta.knapsack([1, 2], [1, 2], -3)
    assert "capacity" in str(e.value)
    with pytest.raises(ValueError):
        dta.knapsack([1, -2], [1, 2], 3)
    with pytest.raises(ValueError):
        dta.knapsack([1, 2], [1, 2], 3, node_limit=-1)
    with pytest.raises(ValueError):
        dta.knapsack(np.array([2**63], dtype=np.uint64), [1], 3)
    with pytest.raises(ValueError) as e:
        dta.multiple_knapsack([1, 2], [1, 2], [3, -1])
    assert str(e.value).startswith("mkp instance: ") and "negative" in str(e.value)
    with pytest.raises(ValueError):
        dta.multiple_knapsack([1, 2], [1, 2], [3, 1], np.ones((2, 3), dtype=bool))
    with pytest.raises(ValueError):
        dta.multiple_knapsack([1, 2], [1, 2], [3, 1], np.full((2, 2), 2))
    with pytest.raises(TypeError):
        dta.multiple_knapsack([1, 2], [1, 2], [3, 1], np.full((2, 2), 0.5))
    with pytest.raises(ValueError) as e:
        dta.linear_assignment(np.array([[1.0, math.nan], [0.0, 1.0]]))
    assert str(e.value).startswith("assignment")
    with pytest.raises(ValueError):
        dta.linear_assignment(np.array([1.0, 2.0]))
    with pytest.raises(TypeError):
        dta.linear_assignment(np.array([["a", "b"]]))
    with pytest.raises(ValueError):
        dta.linear_assignment(np.ones((2, 2)), np.zeros((2, 3), dtype=bool))
    # a NaN on a forbidden pair is never read
    r = dta.linear_assignment(np.array([[math.nan, 1.0], [1.0, math.nan]]), np.eye(2, dtype=bool))
    assert r["status"] == "optimal" and r["value"] == 2.0


def test_empty_instances():
    assert dta.knapsack([], [], 5)["value"] == 0
    assert dta.multiple_knapsack([], [], [1])["assignment"].shape == (0,)
