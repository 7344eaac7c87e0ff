"""impcontact.solve: keys, results, pressures, exceptions and messages against the program."""
import os
import subprocess
import sys

import numpy as np
import pytest

import impcontact
from conftest import py_message, run_cli


def test_default_scene_a0_equals_the_cli():
    assert impcontact.solve().a0 == run_cli("-f", "json").json()["a0"]


def test_keyword_forms_are_one_key():
    a = impcontact.solve(load_P=2e5)
    b = impcontact.solve(**{"load.P": 2e5})
    c = impcontact.solve(**{"load.P": "2e5"})
    assert a.a0 == b.a0 == c.a0 == run_cli("-f", "json", "-s", "load.P=2e5").json()["a0"]
    # underscores after the first belong to the key
    assert impcontact.solve(output_flat_layer=False).values().get("a0_flat_layer") is None
    assert "a0_flat_layer" in impcontact.solve(output_flat_layer=True).values()


def test_result_carries_estimates_warnings_method_n():
    r = impcontact.solve()
    j = run_cli("-f", "json").json()
    assert r.method == j["method"]
    assert r.n == j["n"]
    assert r.estimates == j["error_estimate"]
    assert r.error_estimate_lam == j["error_estimate"]["lam"]
    assert list(r.warnings) == j.get("warnings", [])
    with pytest.raises(AttributeError):
        impcontact.solve(model_alpha0=0.5, model_beta0=2).a0  # nondimensional: no a0


def test_attribute_docs_name_units():
    assert "[m]" in impcontact.Result.a0.__doc__
    assert "[Pa]" in impcontact.Result.p_max.__doc__
    assert "[N/m]" in impcontact.Result.P.__doc__
    assert "[s]" in impcontact.Result.time_s.__doc__
    assert dict(impcontact.quantities())["a0"] == "m"


def test_pressure_is_the_reports_table():
    j = run_cli("-f", "json", "-s", "output.pressure=yes").json()
    x, p = impcontact.solve().pressure(len(j["pressure"]))
    assert isinstance(x, np.ndarray) and x.dtype == float
    assert x.tolist() == j["pressure_physical"]["x_m"] and p.tolist() == j["pressure_physical"]["p_Pa"]
    args = ["model.alpha0=0.5", "model.beta0=2", "output.pressure=yes"]
    j = run_cli("-f", "json", *sum((["-s", a] for a in args), [])).json()
    s, ps = impcontact.solve(model_alpha0=0.5, model_beta0=2).pressure(len(j["pressure"]))
    assert np.column_stack([s, ps]).tolist() == [q[:2] for q in j["pressure"]]
    s, ps = impcontact.solve(model_alpha0=0.5, model_beta0=2).pressure(np.array([-2.0, 0.0, 0.5]))
    assert s.tolist() == [-2.0, 0.0, 0.5] and ps[0] == 0.0 and ps[1] > 0


def test_scene_from_file_and_string(srcdir):
    path = os.path.join(srcdir, "examples", "steel.scene")
    want = run_cli("-f", "json", path).json()["a0"]
    assert impcontact.solve(path).a0 == want
    with open(path) as f:
        assert impcontact.solve(f.read()).a0 == want
    import pathlib
    assert impcontact.solve(pathlib.Path(path), load_P=1e5).a0 == run_cli("-f", "json", "-s", "load.P=1e5", path).json()["a0"]


# Each refusal: the program's message (its -s origin is solve() here) and class.
BAD_KEYS = [
    {"load.P": "abc"},
    {"load.Q": 1},
    {"load.P": -1},
    {"surface.profile": "zigzag"},
    {"solver.method": "fastest"},
    {"model.alpha0": 0.5},
]


@pytest.mark.parametrize("keys", BAD_KEYS, ids=lambda k: ",".join(k))
def test_input_errors_have_the_cli_message(keys):
    args = []
    for k, v in keys.items():
        args += ["-s", "%s=%s" % (k, impcontact._text(v))]
    cli = run_cli(*args)
    assert cli.rc == 2
    with pytest.raises(impcontact.InputError) as e:
        impcontact.solve(**keys)
    assert str(e.value) == py_message(cli.message())
    assert impcontact._impcontact.is_input_error(e.value.status)
    assert isinstance(e.value, ValueError) and isinstance(e.value, impcontact.Error)


def test_a_scene_with_sweep_axes_is_refused(srcdir):
    with pytest.raises(impcontact.InputError) as e:
        impcontact.solve(os.path.join(srcdir, "examples", "fig2.scene"))
    assert "impcontact.sweep()" in str(e.value)


def test_scene_file_errors_are_the_cli_messages(tmp_path):
    bad = tmp_path / "bad.scene"
    bad.write_text("[load]\nP = 1e5\n[surface]\namplitude = lots\n")
    cli = run_cli(str(bad))
    with pytest.raises(impcontact.InputError) as e:
        impcontact.solve(str(bad))
    assert cli.rc == 2 and str(e.value) == cli.message()
    missing = str(tmp_path / "missing.scene")
    cli = run_cli(missing)
    with pytest.raises(impcontact.InputError) as e:
        impcontact.solve(missing)
    assert cli.rc == 2 and str(e.value) == cli.message()
    with pytest.raises(impcontact.InputError) as e:
        impcontact.solve("[load]\nP = x\n")
    assert str(e.value) == "<string>:2: load.P = x: not a number (expected a finite number > 0 (N/m))"
    with pytest.raises(TypeError):
        impcontact.solve(42)


def test_solve_error_carries_the_partial_result_and_estimate():
    cli = run_cli("-s", "solver.tol=1e-16", "-s", "solver.n_max=8")
    assert cli.rc == 1
    with pytest.raises(impcontact.SolveError) as e:
        impcontact.solve(solver_tol=1e-16, solver_n_max=8)
    err = e.value
    assert str(err) == err.message == cli.message()
    assert err.status == 6  # IC_ETOL
    assert err.result is not None and err.result.n == 8
    assert err.estimate == max(err.result.estimates.values()) > 1e-16
    assert "estimate %.3g at n = 8" % err.estimate in str(err)
    assert not impcontact._impcontact.is_input_error(err.status)
    assert isinstance(err, ArithmeticError)


def released_during(fn, attempts=20):
    """Whether the main thread runs Python while fn runs on another thread.  Not timed: with
    a switch interval of 1000 s the interpreter hands the GIL over only when its holder lets it
    go, so the main thread, woken once fn's thread is under way, runs before fn returns only
    if fn released the GIL.  A released GIL may still go unseen when the loaded machine does
    not schedule the main thread before fn takes it back (a solve of 3 ms): some attempts, of
    which a held GIL passes none."""
    return any(released_once(fn) for _ in range(attempts))


def released_once(fn):
    import threading
    started, done = threading.Event(), threading.Event()

    def run():
        started.set()
        fn()
        done.set()
    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        th = threading.Thread(target=run)
        th.start()
        started.wait()
        during = not done.is_set()
        done.wait()
        th.join()
    finally:
        sys.setswitchinterval(old)
    return during


SLOW = [{"model.alpha0": 0.3 + 1e-4 * i, "model.beta0": 2} for i in range(300)]


def test_the_proof_sees_a_held_gil():
    # the control: Python code holds the GIL throughout, and the main thread never runs
    assert not released_during(lambda: sum(range(2 * 10 ** 6)), attempts=3)


def test_gil_is_released_during_a_batch():
    assert released_during(lambda: impcontact.batch(SLOW, jobs=1))


def test_gil_is_released_during_a_solve_and_a_sweep():
    assert released_during(lambda: impcontact.solve(model_alpha0=0.001, model_beta0=1e4))
    assert released_during(lambda: impcontact.sweep("model.alpha0", [0.3 + 1e-3 * i for i in range(100)],
                                                    model_beta0=2))


def test_imports_with_numpy_alone():
    code = ("import sys, impcontact; impcontact.solve(); impcontact.batch([{'load.P': 1e5}]);"
            "mods = {m.split('.')[0] for m in sys.modules};"
            "extra = mods & {'pandas', 'matplotlib', 'scipy', 'pytest'}; assert not extra, extra;"
            "print('ok')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=os.environ)
    assert out.stdout.strip() == "ok", out.stderr
