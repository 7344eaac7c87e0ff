"""impcontact.batch: its table equals the same solves one by one, and the CLI's batch lines."""
import json

import numpy as np
import pytest

import impcontact
from conftest import run_cli

CASES = [{"load.P": 1e5}, {"load_P": 2e5, "surface.amplitude": 2e-6}, {"load.P": "x"},
         {"surface.profile": "triangle"}, {"solver.tol": 1e-16, "solver.n_max": 8}, {"load.Q": 1}]


def check_against_solves(t, cases):
    for i, c in enumerate(cases):
        try:
            r = impcontact.solve(**c)
        except impcontact.InputError as e:
            assert t["status"][i] == 2
            assert t["error"][i] == str(e).replace("solve(): ", "cases[%d]: " % i, 1)
            continue
        except impcontact.SolveError as e:
            assert t["status"][i] == 1 and t["error"][i] == "cases[%d]: %s" % (i, e)
            continue
        assert t["status"][i] == 0 and t["error"][i] == ""
        assert t["method"][i] == r.method
        for name, v in r.values().items():
            # the flat-layer baseline: single solves compute it by default, batch lines
            # (the CLI's too) only where asked (output.flat_layer)
            if not name.startswith("time") and name != "a0_flat_layer":
                assert t[name][i] == v, (i, name)


@pytest.mark.parametrize("jobs", [1, 2, 0])
def test_batch_equals_solves_one_by_one(jobs):
    t = impcontact.batch(CASES, jobs=jobs)
    assert len(t["a0"]) == len(CASES)
    assert list(t["status"]) == [0, 0, 2, 0, 1, 2]
    check_against_solves(t, CASES)


def test_batch_lines_of_the_cli():
    lines = "".join(json.dumps(dict(c, id=i)) + "\n" for i, c in enumerate(
        [{"load.P": 1e5}, {"load.P": "x"}, {"solver.tol": 1e-16, "solver.n_max": 8}]))
    out = [json.loads(l) for l in run_cli("--batch", "-", stdin=lines).out.splitlines()]
    t = impcontact.batch([{"load.P": 1e5, "id": 0}, {"load.P": "x", "id": 1},
                          {"solver.tol": 1e-16, "solver.n_max": 8, "id": 2}])
    assert list(t["id"]) == [0, 1, 2]
    assert t["a0"][0] == out[0]["a0"] and t["lam"][0] == out[0]["lam"]
    for i in (1, 2):
        assert t["status"][i] == out[i]["status"]
        assert t["error"][i] == out[i]["error"].replace("<stdin>:%d: " % (i + 1), "cases[%d]: " % i)


def test_columns_in_record_arrays_and_frames():
    P = np.array([1e5, 2e5, 4e5])
    a = impcontact.batch({"load.P": P, "surface_amplitude": [1e-6, 2e-6, 3e-6]})
    rec = np.rec.fromarrays([P, [1e-6, 2e-6, 3e-6]], names="load_P,surface_amplitude")
    b = impcontact.batch(rec)

    class Frame:  # what batch() asks of a pandas DataFrame, without pandas
        def __init__(self, d):
            self.d = d
            self.columns = list(d)

        def __getitem__(self, k):
            return self.d[k]
    c = impcontact.batch(Frame({"load.P": P, "surface.amplitude": np.array([1e-6, 2e-6, 3e-6])}))
    assert np.array_equal(a["a0"], b["a0"]) and np.array_equal(a["a0"], c.a0)
    assert a.a0[2] == impcontact.solve(load_P=4e5, surface_amplitude=3e-6).a0
    with pytest.raises(ValueError):
        impcontact.batch({"load.P": [1, 2], "surface.amplitude": [1]})


def test_empty_batch_and_bad_base():
    t = impcontact.batch([])
    assert len(t["status"]) == 0
    with pytest.raises(impcontact.InputError):
        impcontact.batch([{}], load_P="x")
