"""impcontact.sweep: the CLI's --sweep table, warm starts and all, and its messages."""
import numpy as np
import pytest

import impcontact
from conftest import run_cli


def test_sweep_equals_the_cli_sweep():
    vals = [5e4, 1e5, 2e5, 4e5]
    t = impcontact.sweep("load.P", vals)
    rows = run_cli("-f", "json", "--sweep", "load.P=" + ",".join(repr(v) for v in vals)).json()["rows"]
    assert t["load.P"].tolist() == vals
    for i, row in enumerate(rows):
        for name, v in row.items():
            if isinstance(v, float) and name in t and not name.startswith("time"):
                assert t[name][i] == v, (i, name)
    assert list(t["method"]) == [r["method"] for r in rows] if "method" in rows[0] else True


def test_sweep_choice_key_and_keywords():
    t = impcontact.sweep("surface_profile", ["sine", "triangle"], load_P=2e5)
    assert list(t["surface.profile"]) == ["sine", "triangle"]
    assert t["a0"][1] == run_cli("-f", "json", "-s", "load.P=2e5", "--sweep",
                                 "surface.profile=sine,triangle").json()["rows"][1]["a0"]


def test_sweep_errors_name_the_point():
    cli = run_cli("--sweep", "load.P=100000.0,-1")
    with pytest.raises(impcontact.InputError) as e:
        impcontact.sweep("load.P", [1e5, -1])
    assert cli.rc == 2 and str(e.value) == cli.message().replace("--sweep", "sweep()")
    with pytest.raises(impcontact.InputError):
        impcontact.sweep("load.Q", [1])
