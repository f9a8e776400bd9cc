"""examples/notebook.py runs from top to bottom and draws its pictures."""

import os
import runpy
from pathlib import Path

HERE = Path(__file__).resolve().parent


def test_notebook_runs(tmp_path, monkeypatch):
    monkeypatch.setenv("CMOTION_NOTEBOOK_OUT", str(tmp_path))
    monkeypatch.delenv("DISPLAY", raising=False)
    runpy.run_path(str(HERE / "notebook.py"), run_name="__main__")
    for name in ("animated.png", "repaired.png"):
        assert (tmp_path / name).stat().st_size > 1000
