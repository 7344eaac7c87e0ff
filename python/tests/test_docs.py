"""help() and pydoc name the keys, their units and ranges (the registry of --list-keys), and
the type stubs name the public functions."""
import os
import pydoc

import impcontact
from conftest import run_cli


def test_pydoc_lists_every_key_with_unit_and_range():
    text = pydoc.render_doc(impcontact, renderer=pydoc.plaintext)
    for line in run_cli("--list-keys").out.splitlines():
        name, unit, help_ = line.split(None, 2)
        assert name in text
        row = [l for l in text.splitlines() if l.split()[:1] == [name]]
        assert row and row[0].split()[1] == unit and help_ in " ".join(row[0].split()), name
    assert "load.P" in impcontact.solve.__doc__ and "N/m" in impcontact.solve.__doc__


def test_keys_and_quantities():
    names = [k[0] for k in impcontact.keys()]
    assert names == [l.split()[0] for l in run_cli("--list-keys").out.splitlines()]
    choices = dict((k[0], k[3]) for k in impcontact.keys())
    assert "sine" in choices["surface.profile"]
    q = [n for n, _ in impcontact.quantities()]
    assert q[:4] == ["alpha0", "beta0", "kappa", "lam"] and "a0" in q


def test_stubs_name_the_api():
    stub = os.path.join(os.path.dirname(impcontact.__file__), "__init__.pyi")
    text = open(stub).read()
    for f in ("def solve", "def batch", "def sweep", "class Result", "class SolveError", "class InputError",
              "def pressure"):
        assert f in text, f
    assert impcontact.__version__ == run_cli("--version").out.split()[1]
