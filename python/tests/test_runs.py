"""Runs in Python against `dta run`: every column of the CSV, the JSON records, options, errors,
and run_many on threads (the GIL released) against sequential runs."""
import json
import math
import threading

import numpy as np
import pytest

import dta
from conftest import VERIFICATION, cli_error, csv_rows, run_cli

ALLOCATORS = list(dta.allocator_names())


def same_as_csv(row, result):
    """Every column of a `dta run` CSV row equals the module's value, exactly."""
    assert list(result)[: len(dta.run_columns())] == dta.run_columns()
    assert list(row) == dta.run_columns()
    for col in dta.run_columns():
        field, value = row[col], result[col]
        if col in ("scenario", "allocator"):
            assert field == value, col
        elif col in ("run_seed", "tasks", "robots"):
            assert int(field) == value, col
        elif field == "":
            assert value is None, col
        else:
            assert value is not None and float(field) == value, (col, field, value)


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    folder = tmp_path_factory.mktemp("generated")
    files = []
    for s in dta.generate([5, 12], [3], "MULTI", count=1, seed=11) + dta.generate([8], [4], "ANY", central=True,
                                                                                     count=1, seed=3):
        path = folder / s.name
        s.write(str(path))
        files.append(str(path))
    return files


def test_allocator_names_cover_the_registry():
    names = dta.allocator_names()
    assert {"uf", "rs", "cnp", "ks"} <= set(names)
    assert names["uf"]["label"] == "UF"


@pytest.mark.parametrize("seed", [1, 5])
def test_every_allocator_matches_dta_run(generated, seed):
    files = [str(p) for p in VERIFICATION[:3]] + generated
    _, out, _ = run_cli("run", *files, "--allocator", ",".join(ALLOCATORS), "--format", "csv", "--run-seed", seed,
                        "--quiet")
    rows = csv_rows(out)
    assert len(rows) == len(files) * len(ALLOCATORS)
    i = 0
    for f in files:
        s = dta.Scenario.load(f)
        for a in ALLOCATORS:
            same_as_csv(rows[i], dta.run(s, a, run_seed=seed))
            i += 1


def test_options_match_the_flags(generated):
    flags = ["--set", "m=200", "--set", "s=50", "--set", "w_d=0.4", "--set", "w_p=0.2", "--set", "w_s=0.2",
             "--set", "w_r=0.2", "--endurance", "900", "--max-cycles", "2500", "--message-loss", "0.2",
             "--comm-range", "350", "--auction-period", "4", "--no-early-stop"]
    options = dta.Options(m=200, s=50, weights=(0.4, 0.2, 0.2, 0.2), endurance=900, max_cycles=2500,
                          message_loss=0.2, comm_range=350, allocator_options={"auction_period": 4}, early_stop=False)
    assert options.m == 200 and options.s == 50 and options.weights == (0.4, 0.2, 0.2, 0.2)
    assert options.max_cycles == 2500 and options.endurance == 900 and options.comm_range == 350
    _, out, _ = run_cli("run", *generated, "--allocator", "uf,cnp,rs", "--run-seed", 9, *flags, "--quiet")
    rows = csv_rows(out)
    i = 0
    for f in generated:
        s = dta.Scenario.load(f)
        for a in ("uf", "cnp", "rs"):
            same_as_csv(rows[i], dta.run(s, a, options, run_seed=9))
            # the same options given as keywords
            same_as_csv(rows[i], dta.run(s, a, run_seed=9, m=200, s=50, weights=(0.4, 0.2, 0.2, 0.2), endurance=900,
                                         max_cycles=2500, message_loss=0.2, comm_range=350,
                                         allocator_options={"auction-period": 4}, early_stop=False))
            i += 1


def test_set_dict_and_normalized_weights(generated):
    _, out, _ = run_cli("run", generated[0], "--allocator", "uf", "--set", "w_d=1", "--set", "w_p=1",
                        "--normalize-weights", "--set", "d_max=400", "--quiet")
    r = dta.run(dta.Scenario.load(generated[0]), "uf", set={"w_d": 1, "w_p": 1, "d_max": 400}, normalize_weights=True)
    same_as_csv(csv_rows(out)[0], r)


def test_records_match_the_json(generated):
    f = generated[1]
    _, out, _ = run_cli("run", f, "--allocator", "uf,ks", "--format", "json", "--quiet")
    runs = json.loads(out)
    s = dta.Scenario.load(f)
    for expected, a in zip(runs, ("uf", "ks")):
        got = dta.run(s, a)
        for key in ("task_records", "robot_records"):
            records = expected[key]
            columns = got[key]
            assert list(columns) == list(records[0])
            for name, array in columns.items():
                assert isinstance(array, np.ndarray) and not array.flags.writeable
                want = [(-1 if r[name] is None else r[name]) for r in records]
                assert array.tolist() == want, (key, name)
        for col in dta.run_columns()[5:]:
            v = expected[col]
            assert (got[col] is None) if v is None else got[col] == v, col


def test_undefined_metrics_are_none():
    s = dta.Scenario.parse("0: UAV<0> enters at pt<10,20> heading<0> with capability<BOMB> and rank<0>.\n", name="empty")
    r = dta.run(s, "uf")
    assert r["tasks"] == 0 and r["pct_complete"] is None and r["reactivity"] is None
    assert r["task_records"]["id"].shape == (0,)


def test_run_many_on_threads_is_the_sequential_runs(generated):
    scenarios = [dta.Scenario.load(f) for f in generated] + [dta.Scenario.load(str(p)) for p in VERIFICATION]
    jobs = [(s, a) for s in scenarios for a in ("uf", "cnp", "ks", "rs", "cbba")]
    options = dta.Options(message_loss=0.1)
    sequential = [dta.run(s, a, options, run_seed=4) for s, a in jobs]
    for threads in (1, 2, 0):
        parallel = dta.run_many(jobs, options, run_seed=4, threads=threads)
        assert len(parallel) == len(jobs)
        for p, q in zip(parallel, sequential):
            assert_same_result(p, q)
    assert_same_result(dta.run_many(jobs[:1], run_seed=4, message_loss=0.1)[0], sequential[0])


def test_runs_from_python_threads_release_the_gil(generated):
    scenarios = [dta.Scenario.load(f) for f in generated]
    jobs = [(s, a) for s in scenarios for a in ("uf", "ssi", "hungarian")] * 3
    expected = [dta.run(s, a) for s, a in jobs]
    results = [None] * len(jobs)
    ticks = []
    stop = threading.Event()

    def ticker():  # Python code runs while the runs do
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    def worker(k):
        for j in range(k, len(jobs), 3):
            results[j] = dta.run(*jobs[j])

    t = threading.Thread(target=ticker)
    t.start()
    workers = [threading.Thread(target=worker, args=(k,)) for k in range(3)]
    for w in workers:
        w.start()
    many = dta.run_many(jobs, threads=2)
    for w in workers:
        w.join()
    stop.set()
    t.join()
    assert ticks
    for r, m, e in zip(results, many, expected):
        assert_same_result(r, e)
        assert_same_result(m, e)


def test_python_threads_run_during_run_many():
    """With the GIL held for the call, a Python thread could not tick while run_many runs."""
    scenarios = dta.generate([50], [10], "ANY", count=4, seed=2)
    jobs = [(s, a) for s in scenarios for a in ("uf", "cnp", "ks", "ssi")]
    ticks = []
    stop = threading.Event()
    started = threading.Event()

    def ticker():
        started.set()
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.0005)

    t = threading.Thread(target=ticker)
    t.start()
    started.wait()
    before = len(ticks)
    dta.run_many(jobs, threads=1)
    during = len(ticks) - before
    stop.set()
    t.join()
    assert during >= 3, during


def assert_same_result(p, q):
    assert list(p) == list(q)
    for k in dta.run_columns():
        assert p[k] == q[k] or (isinstance(p[k], float) and math.isnan(p[k]) and math.isnan(q[k])), k
    for key in ("task_records", "robot_records"):
        for name in p[key]:
            assert np.array_equal(p[key][name], q[key][name]), (key, name)


def test_bad_input_raises_with_the_program_message(generated):
    s = dta.Scenario.load(generated[0])
    with pytest.raises(ValueError) as e:
        dta.run(s, "nope")
    assert str(e.value) == cli_error("run", generated[0], "--allocator", "nope")
    with pytest.raises(ValueError) as e:
        dta.run_many([(s, "uf"), (s, "ufx")])
    assert str(e.value) == cli_error("run", generated[0], "--allocator", "ufx")
    with pytest.raises(ValueError) as e:
        dta.Options(message_loss=1.5)
    assert str(e.value) == cli_error("run", generated[0], "--message-loss", "1.5")
    with pytest.raises(ValueError) as e:
        dta.Options(s=-1)
    assert str(e.value) == cli_error("run", generated[0], "--set", "s=-1")
    with pytest.raises(ValueError) as e:
        dta.Options(set={"w_d": 0.9})
    assert str(e.value) == cli_error("run", generated[0], "--set", "w_d=0.9")
    with pytest.raises(ValueError) as e:
        dta.Options(set={"bogus": 1})
    assert str(e.value) == cli_error("run", generated[0], "--set", "bogus=1")
    with pytest.raises(ValueError) as e:
        dta.Options(allocator_options={"auction-period": 0})
    assert str(e.value) == cli_error("run", generated[0], "--auction-period", "0")
    with pytest.raises(ValueError):
        dta.Options(allocator_options={"no-such-option": 1})
    with pytest.raises(ValueError):
        dta.Options(endurance=float("nan"))
    with pytest.raises(ValueError):
        dta.Options(weights=(0.5, 0.5))
    with pytest.raises(TypeError):
        dta.Options(allocator_options={"auction-period": "four"})
    with pytest.raises(TypeError):
        dta.run(s, "uf", dta.Options(), m=200)
    with pytest.raises(TypeError):
        dta.run(s, "uf", no_such_keyword=1)
    with pytest.raises(TypeError):
        dta.run("not a scenario", "uf")
