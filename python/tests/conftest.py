"""Shared fixtures of the Python package's tests (run by tests/python.sh from make check, with
PYTHONPATH at the build's python/ and IMPCONTACT the uninstalled program)."""
import json
import os
import subprocess

import pytest

SRCDIR = os.environ.get("srcdir") or os.path.join(os.path.dirname(__file__), "..", "..")
IMPCONTACT = os.environ.get("IMPCONTACT") or os.path.join(SRCDIR, "src", "impcontact")


class Run:
    def __init__(self, rc, out, err):
        self.rc, self.out, self.err = rc, out, err

    def json(self):
        return json.loads(self.out)

    def message(self):
        """The program's last error line without its "impcontact: " prefix."""
        lines = [l for l in self.err.splitlines() if l.startswith("impcontact: ") and "warning:" not in l]
        return lines[-1][len("impcontact: "):] if lines else ""


def run_cli(*args, stdin=None, cwd=None):
    p = subprocess.run([IMPCONTACT, "--no-progress", *args], input=stdin, capture_output=True, text=True,
                       cwd=cwd or SRCDIR)
    return Run(p.returncode, p.stdout, p.stderr)


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def srcdir():
    return SRCDIR


def py_message(cli_message, origin="solve()"):
    """The program's message as the Python call words it: the keys it was given are named by
    the call (solve()), where the program names its -s option."""
    m = cli_message
    if m.startswith("-s: "):
        m = origin + ": " + m[4:]
    return m.replace(" at -s ", " at %s " % origin)
