"""Allocators written in Python (dta.Allocator): the UF re-implementation of examples/python equals
the built-in uf on the verification scenarios and 200 generated ones, messages are counted as the
built-ins' are, and errors name the run."""
import math
import pathlib
import sys

import numpy as np
import pytest

import dta
from conftest import VERIFICATION

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"))
from nearest import Nearest  # noqa: E402
from utility import Utility  # noqa: E402

TWO_TASKS = """\
0.0: UAV<0> enters at pt<100.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> and rank<0>.
0.0: UAV<1> enters at pt<200.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> and rank<0>.
0.0: T<3> appears at pt<110.0, 100.0> with priority<1> requiring capability<BOMB>.
0.0: T<5> appears at pt<190.0, 100.0> with priority<1> requiring capability<BOMB>.
0.0: T<8> appears at pt<150.0, 100.0> with priority<2> requiring capability<CHEMICAL>.
"""


def assert_same_run(mine, built_in):
    """Every metric and record of two runs, exactly; only the allocator label differs."""
    for col in dta.run_columns():
        if col != "allocator":
            assert mine[col] == built_in[col], (mine["scenario"], col, mine[col], built_in[col])
    for records in ("task_records", "robot_records"):
        assert mine[records].keys() == built_in[records].keys()
        for key, column in built_in[records].items():
            np.testing.assert_array_equal(mine[records][key], column, err_msg=f"{mine['scenario']} {records}.{key}")


@pytest.mark.parametrize("path", VERIFICATION, ids=lambda p: p.stem)
def test_python_uf_equals_uf_on_verification_scenarios(path):
    s = dta.Scenario.load(str(path))
    mine = dta.run(s, allocator=Utility())
    assert mine["allocator"] == "uf-python"
    assert_same_run(mine, dta.run(s, "uf"))


def generated_200():
    out = []
    for i, (family, central) in enumerate([("BOMB", False), ("ANY", False), ("ANY", True), ("MULTI", False)]):
        out += dta.generate([1, 2, 5, 10, 25], [1, 2, 5, 10], family, central=central, count=2, seed=40 + i)
    out += dta.generate([50], [5], "MULTI", count=20, seed=50)
    out += dta.generate([40], [3], "ANY", central=True, count=20, seed=51)
    return out


def test_python_uf_equals_uf_on_200_generated_scenarios():
    scenarios = generated_200()
    assert len(scenarios) == 200
    variants = [dta.Options(), dta.Options(message_loss=0.1), dta.Options(weights=(0.4, 0.3, 0.2, 0.1), m=150, s=60),
                dta.Options(set={"d_max": 300}, endurance=600)]
    for k, s in enumerate(scenarios):
        options = variants[k % len(variants)]
        assert_same_run(dta.run(s, Utility(), options, run_seed=k), dta.run(s, "uf", options, run_seed=k))


def test_python_uf_equals_uf_with_linear_proximity(scratch):
    config = scratch / "linear.cfg"
    config.write_text("MobileRobot.ProximityCalculatorClassName = LinearProximityCalculator\n")
    options = dta.Options(config=str(config))
    assert options.proximity == "linear"
    for s in dta.generate([10, 25], [2, 5], "MULTI", count=2, seed=8):
        assert_same_run(dta.run(s, Utility(), options), dta.run(s, "uf", options))


def test_nearest_goes_to_the_nearest_suitable_task():
    s = dta.Scenario.parse(TWO_TASKS, name="two.txt")
    r = dta.run(s, allocator=Nearest())
    assert r["allocator"] == "nearest" and r["scenario"] == "two.txt"
    tasks = r["task_records"]
    by_id = {int(i): k for k, i in enumerate(tasks["id"])}
    # each robot takes the task 10 away; nobody suits the CHEMICAL task
    assert tasks["completed_by"][by_id[3]] == 0 and tasks["completion_cycle"][by_id[3]] == 10
    assert tasks["completed_by"][by_id[5]] == 1 and tasks["completion_cycle"][by_id[5]] == 10
    assert tasks["completed_by"][by_id[8]] == -1
    assert r["tasks_completed"] == 2
    # the utility robot's messages: 3 announcements to 2 robots, each completion to the broadcaster and the other robot
    assert r["msg_task_announce"] == 6 and r["msg_task_completed"] == 4 and r["messages"] == 10


class Claiming(dta.Allocator):
    """The lowest active task no other robot claims, announced with an intent."""

    def __init__(self):
        self.intents_heard = 0
        self.claims_seen = 0
        self.views = []

    def decide(self, view):
        self.views.append(view)
        self.intents_heard += sum(1 for m in view.inbox if m.type == "intent")
        for m in view.inbox:
            if m.type == "intent":
                assert isinstance(m.sender, int) and m.value == 2.5
        for t in view.tasks:
            if t.status == "active" and t.suitable:
                if t.claimed_by is not None and t.claimed_by != view.robot:
                    self.claims_seen += 1
                    continue
                if t.id != view.target:
                    view.send("intent", t.id, value=2.5)
                return t.id
        return None


def test_messages_are_counted_and_delivered():
    s = dta.Scenario.parse(TWO_TASKS, name="two.txt")
    a = Claiming()
    r = dta.run(s, allocator=a)
    assert r["allocator"] == "Claiming"
    assert r["msg_intent"] > 0 and r["msg_intent"] == a.intents_heard
    assert a.claims_seen > 0
    assert r["messages"] == sum(r[c] for c in dta.run_columns() if c.startswith("msg_"))
    assert {m.sender for v in a.views for m in v.inbox if m.type == "task_announce"} == {"broadcaster"}
    with pytest.raises(ValueError, match="decision is over"):
        a.views[0].send("intent", 3)


def test_view_contents():
    seen = []

    class Watch(dta.Allocator):
        neighbours = True

        def start(self, run):
            assert run.scenario.name == "two.txt" and run.run_seed == 4
            assert run.suitability.shape == (7, 7) and run.rarity.shape == (7,)
            assert run.options.endurance == 700

        def decide(self, view):
            seen.append((view.robot, view.cycle, view.x, view.energy, list(view.neighbours),
                         [(t.id, t.status, t.suitable, t.priority) for t in view.tasks]))
            return Nearest.decide(self, view)

    dta.run(dta.Scenario.parse(TWO_TASKS, name="two.txt"), Watch(), endurance=700, run_seed=4)
    assert seen[0][:5] == (0, 0, 100.0, 700.0, [1])
    assert seen[0][5] == [(3, "active", True, 1), (5, "active", True, 1), (8, "active", False, 2)]
    # after the completions, each robot sees both done
    assert [t[1] for t in seen[-1][5]][:2] == ["completed", "completed"]


def run_with(decide, name="Bad"):
    cls = type(name, (dta.Allocator,), {"decide": lambda self, view: decide(view)})
    return dta.run(dta.Scenario.parse(TWO_TASKS, name="two.txt"), allocator=cls())


def test_an_exception_in_python_names_the_run():
    def boom(view):
        if view.robot == 1:
            raise KeyError("lost")
        return None

    with pytest.raises(dta.AllocatorError) as e:
        run_with(boom, "Boom")
    assert str(e.value).startswith("dta.run: allocator 'Boom' on scenario 'two.txt': robot 1 at cycle 0: KeyError")
    assert isinstance(e.value.__cause__, KeyError)

    class NoDecide(dta.Allocator):
        pass

    with pytest.raises(dta.AllocatorError, match="NoDecide.decide") as e:
        dta.run(dta.Scenario.parse(TWO_TASKS, name="two.txt"), allocator=NoDecide())
    assert isinstance(e.value.__cause__, NotImplementedError)

    class BadStart(dta.Allocator):
        def start(self, run):
            raise RuntimeError("no")

    with pytest.raises(dta.AllocatorError, match="'BadStart' on scenario 'two.txt': start: RuntimeError: no"):
        dta.run(dta.Scenario.parse(TWO_TASKS, name="two.txt"), allocator=BadStart())


def test_bad_decisions_are_value_and_type_errors():
    with pytest.raises(ValueError, match=r"robot 0 at cycle 0: decide\(\) returned task 99, which is not an active "
                                         r"task of its view \(active: 3, 5, 8\)"):
        run_with(lambda view: 99)
    with pytest.raises(TypeError, match=r"decide\(\) returned a str, not a task number"):
        run_with(lambda view: "3")
    with pytest.raises(TypeError, match=r"returned a bool"):
        run_with(lambda view: True)
    def numpy_int(view):
        active = {t.id for t in view.tasks if t.status == "active"}
        return np.int64(3) if view.robot == 0 and 3 in active else None

    assert run_with(numpy_int)["tasks_completed"] == 1

    def bad_send(view):
        view.send("award", 3)

    with pytest.raises(ValueError, match=r"'Bad' on scenario 'two.txt': robot 0 at cycle 0: send: unknown message "
                                         r"type 'award' \(valid: task_announce, task_completed, bid, intent\)"):
        run_with(bad_send)
    with pytest.raises(ValueError, match="send: task 4 is not in its view"):
        run_with(lambda view: view.send("bid", 4))
    with pytest.raises(TypeError, match="send: value must be a number, not a str"):
        run_with(lambda view: view.send("bid", 3, value="high"))
    with pytest.raises(TypeError, match="send: type must be a str, not a int"):
        run_with(lambda view: view.send(1, 3))

    def send_to_self(view):
        view.send("bid", 3, to=view.robot)

    with pytest.raises(ValueError, match="to = 0 is not another robot"):
        run_with(send_to_self)
    with pytest.raises(TypeError, match=r"allocator is the class Nearest; pass an instance, Nearest\(\)"):
        dta.run(dta.Scenario.parse(TWO_TASKS, name="two.txt"), allocator=Nearest)
    with pytest.raises(TypeError, match=r"allocator must be a name \(str\) or a dta.Allocator instance, not int"):
        dta.run(dta.Scenario.parse(TWO_TASKS, name="two.txt"), allocator=3)

    with pytest.raises(TypeError, match="run_many: allocators are given by name \\(str\\), not Nearest; run a "
                                        "dta.Allocator with dta.run"):
        dta.run_many([(dta.Scenario.parse(TWO_TASKS, name="two.txt"), Nearest())])

    class BadName(dta.Allocator):
        name = 3

    with pytest.raises(TypeError, match="name must be a str"):
        dta.run(dta.Scenario.parse(TWO_TASKS, name="two.txt"), allocator=BadName())
