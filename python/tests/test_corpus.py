"""Every quantity of the corpus scenes (tests/corpus/cases.txt) equals the program's JSON
report to the last digit: the JSON prints each number with the shortest of %.15g to %.17g
that reads back as the same double, so == on the parsed numbers is exact.  Failing cases
raise the exception of their exit status with the program's message."""
import math
import os
import shlex

import pytest

import impcontact
from conftest import SRCDIR, py_message, run_cli

CASES = []
with open(os.path.join(SRCDIR, "tests", "corpus", "cases.txt")) as f:
    for line in f:
        if line.startswith("#") or "\t" not in line:
            continue
        name, args = line.rstrip("\n").split("\t", 1)
        words = shlex.split(args)
        if {"--sweep", "--batch", "--convergence", "--explicit"} & set(words) or any(w.startswith("<") for w in words):
            continue  # single solves only (the model); sweeps and batches have their own tests
        scene = [w for w in words if w.startswith(("examples/", "corpus/"))]
        if scene and "[sweep]" in open(os.path.join(SRCDIR, "tests" if scene[0].startswith("corpus/") else "",
                                                    scene[0])).read():
            continue  # a scene file's own sweep: test_sweep.py
        CASES.append((name, words))


def parse(words):
    keys, scene, i = {}, None, 0
    while i < len(words):
        w = words[i]
        if w in ("-f", "--format"):
            i += 2
            continue
        if w == "-s":
            k, _, v = words[i + 1].partition("=")
            keys[k] = v
            i += 2
            continue
        if w.startswith("-") and w != "-":
            raise ValueError(w)
        scene = w
        i += 1
    return scene, keys


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    """The corpus's scratch directory: examples/ and corpus/ beside each other."""
    d = tmp_path_factory.mktemp("corpus")
    os.symlink(os.path.abspath(os.path.join(SRCDIR, "examples")), d / "examples")
    os.symlink(os.path.abspath(os.path.join(SRCDIR, "tests", "corpus")), d / "corpus")
    return d


def same(a, b):
    return a == b or (b is None and not math.isfinite(a))


@pytest.mark.parametrize("name,words", CASES, ids=[c[0] for c in CASES])
def test_corpus_case(name, words, scratch, monkeypatch):
    scene, keys = parse(words)
    args = [w for w in words]
    # the program's JSON report of the same scene
    clean = []
    i = 0
    while i < len(args):
        if args[i] in ("-f", "--format"):
            i += 2
            continue
        clean.append(args[i])
        i += 1
    cli = run_cli("-q", "-f", "json", *clean, cwd=str(scratch))
    monkeypatch.chdir(scratch)
    if cli.rc:
        cls = impcontact.InputError if cli.rc == 2 else impcontact.SolveError
        with pytest.raises(cls) as e:
            impcontact.solve(scene, **keys)
        assert str(e.value) == py_message(cli.message())
        return
    r = impcontact.solve(scene, **keys)
    j = cli.json()
    got = r.values()
    assert r.method == j["method"]
    assert list(r.warnings) == [py_message(w) for w in j.get("warnings", [])]
    compared = 0
    for k, v in j.items():
        if k.startswith("time") or isinstance(v, bool) or not isinstance(v, (int, float)) and v is not None:
            continue
        if v is None:
            assert k not in got or not math.isfinite(got[k]), k
            continue
        assert got[k] == v, (k, got[k], v)
        compared += 1
    for k, v in (j.get("error_estimate") or {}).items():
        assert same(got["error_estimate." + k], v), k
        compared += 1
    # and nothing Python reports is missing from the JSON
    for k in got:
        if k.startswith("time"):
            continue
        if k.startswith("error_estimate."):
            assert k[15:] in (j.get("error_estimate") or {}), k
        else:
            assert k in j, k
    assert compared >= 3
