"""examples/python/load_width.py draws its figure (skipped without matplotlib)."""
import os
import subprocess
import sys

import pytest

from conftest import SRCDIR


def test_load_width_example(tmp_path):
    pytest.importorskip("matplotlib")
    script = os.path.join(SRCDIR, "examples", "python", "load_width.py")
    out = tmp_path / "load-width.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, script, "--points", "6", "-o", str(out)], capture_output=True, text=True,
                       env=env)
    assert p.returncode == 0, p.stderr
    assert out.stat().st_size > 10000
    assert "Hertz" in p.stdout
