"""Every examples/python/*.py runs briefly (--quick) and exits 0."""
import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = sorted((pathlib.Path(__file__).resolve().parents[2] / "examples" / "python").glob("*.py"))


def test_there_are_examples():
    assert len(EXAMPLES) >= 4


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_example_runs(example, root, tmp_path):
    args = [sys.executable, str(example), "--quick"]
    if example.stem == "scripted_operator":
        args += ["--out", str(tmp_path / "operator.png")]
    env = {**os.environ, "MPLBACKEND": "Agg"}
    r = subprocess.run(args, cwd=root, capture_output=True, text=True, timeout=240, env=env)
    assert r.returncode == 0, f"{example.name}:\n{r.stdout}\n{r.stderr}"
    assert r.stdout.strip()
    if example.stem == "scripted_operator":
        assert (tmp_path / "operator.png").stat().st_size > 1000
