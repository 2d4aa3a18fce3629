"""Scenarios in Python against `dta scenario show` and `dta generate`."""
import numpy as np
import pytest

import dta
from conftest import VERIFICATION, cli_error, run_cli


@pytest.mark.parametrize("path", VERIFICATION, ids=lambda p: p.name)
def test_canonical_text_is_scenario_show(path):
    s = dta.Scenario.load(str(path))
    assert s.name == str(path)
    _, shown, _ = run_cli("scenario", "show", path)
    assert s.to_text() == shown
    again = dta.Scenario.parse(shown, name="again")
    assert again == s and again.name == "again"


def test_columns_are_read_only_arrays_in_id_order():
    s = dta.Scenario.load(str(VERIFICATION[0]))
    robots, tasks = s.robots, s.tasks
    assert list(robots) == ["id", "x", "y", "heading", "speed", "capabilities", "rank", "enter_time"]
    assert list(tasks) == ["id", "x", "y", "priority", "capabilities", "appear_time"]
    for cols, n in ((robots, s.num_robots), (tasks, s.num_tasks)):
        for name, a in cols.items():
            assert isinstance(a, np.ndarray) and a.shape == (n,), name
            assert not a.flags.writeable, name
            with pytest.raises(ValueError):
                a[...] = 0
        assert np.all(np.diff(cols["id"]) > 0)
    assert robots["id"].dtype == np.int64 and robots["x"].dtype == np.float64
    assert tasks["capabilities"].dtype == np.uint8
    text = s.to_text()
    for t in range(s.num_tasks):
        assert f"T<{tasks['id'][t]}>" in text
        names = dta.capability_names(int(tasks["capabilities"][t]))
        assert all(n in dta.CAPABILITIES for n in names.split(","))


def test_scenario_columns_read_the_text():
    s = dta.Scenario.parse("area<1000,500>.\n"
                           "0: UAV<4> enters at pt<10,20> heading<90> with speed<2> and capability<BOMB,MISSILE> and rank<1>.\n"
                           "5: T<7> appears at pt<30,40> with priority<2> requiring capability<BOMB>.\n", name="mini")
    assert s.area == (1000.0, 500.0)
    r, t = s.robots, s.tasks
    assert r["id"].tolist() == [4] and r["x"].tolist() == [10.0] and r["y"].tolist() == [20.0]
    assert r["heading"].tolist() == [90.0] and r["speed"].tolist() == [2.0]
    assert dta.capability_names(int(r["capabilities"][0])) == "BOMB,MISSILE"
    assert t["id"].tolist() == [7] and t["priority"].tolist() == [2] and t["appear_time"].tolist() == [5.0]


@pytest.mark.parametrize("family,central", [("ANY", False), ("MULTI", True), ("BOMB", False), ("infra_red", True)])
def test_generate_is_dta_generate(scratch, family, central):
    args = ["generate", "--tasks", "2,5", "--robots", "1,3", "--family", family, "--count", "3", "--seed", "7",
            "--out", scratch]
    if central:
        args.append("--central")
    run_cli(*args)
    made = dta.generate([2, 5], "1,3", family, central=central, count=3, seed=7)
    files = sorted(p.name for p in scratch.glob("*.txt"))
    assert sorted(s.name for s in made) == files and len(files) == 12
    for s in made:
        assert s.to_text() == (scratch / s.name).read_text()
    (scratch / "back.txt").write_text(made[0].to_text())
    made[0].write(str(scratch / "written.txt"))
    assert (scratch / "written.txt").read_text() == (scratch / made[0].name).read_text()


def test_generate_area_and_bad_family():
    s = dta.generate(3, 2, "ANY", count=1, area=(100.0, 50.0))[0]
    assert s.area == (100.0, 50.0)
    assert np.all(s.tasks["x"] <= 100.0) and np.all(s.tasks["y"] <= 50.0)
    with pytest.raises(ValueError) as e:
        dta.generate(3, 2, "NOPE", count=1)
    assert str(e.value) == cli_error("generate", "--tasks", "3", "--robots", "2", "--family", "NOPE", "--count", "1",
                                     "--out", "/nonexistent-dta-dir")
    with pytest.raises(ValueError):
        dta.generate(0, 2, "ANY", count=1)
    with pytest.raises(TypeError):
        dta.generate([1.5], 2, "ANY")


def test_bad_scenario_text_gives_the_reader_message(scratch):
    bad = scratch / "bad.txt"
    bad.write_text("0: UAV<1> enters at pt<10,20> heading<0> with capability<BOMB> and rank<1>.\n"
                   "1: T<1> appears at pt<5> with priority<1> requiring capability<BOMB>.\n")
    with pytest.raises(ValueError) as e:
        dta.Scenario.load(str(bad))
    assert str(e.value) == cli_error("scenario", "show", bad)
    with pytest.raises(ValueError) as e2:
        dta.Scenario.parse(bad.read_text(), name=str(bad))
    assert str(e2.value) == str(e.value)
    with pytest.raises(ValueError):
        dta.Scenario.load(str(scratch / "missing.txt"))
