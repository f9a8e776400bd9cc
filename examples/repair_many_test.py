"""examples/repair_many.py on a LocalCluster of 2 workers: 8 clips repaired
as one process repairs them, a broken clip named while the others are
written, and a rerun that skips what is done."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import cmotion

HERE = Path(__file__).resolve().parent
CASES = [("walk", "stocky"), ("walk", "child"), ("run", "adult"), ("wave", "tall-slim"),
         ("walk", "tall-slim"), ("squat", "adult"), ("kick", "stocky"), ("run", "child")]


@pytest.fixture(scope="module")
def clips(tmp_path_factory):
    root = tmp_path_factory.mktemp("many")
    (root / "clips").mkdir()
    for k, (motion, body) in enumerate(CASES):
        clip = cmotion.synth(motion, body, frames=14, size="120x110")
        folder = root / "clips" / f"clip{k}"
        cmotion.write(folder, clip)
        for i in (5, 6, 7):
            (folder / f"frame_{i:04d}.png").unlink()
            (folder / f"mask_{i:04d}.png").unlink()
    broken = root / "clips" / "broken"
    broken.mkdir()
    for i in range(4):
        (broken / f"frame_{i:04d}.png").write_bytes(b"not a picture")
    cmotion.write(root / "reference",
                  cmotion.synth("walk", "adult", frames=16, size="120x110", background="plain"))
    return root


def run_many(root, *extra):
    return subprocess.run(
        [sys.executable, str(HERE / "repair_many.py"), str(root / "clips"), "--output",
         str(root / "out"), "--reference", str(root / "reference"), "--workers", "2", *extra],
        capture_output=True, text=True, timeout=600)


def test_many_clips_on_a_local_cluster(clips):
    done = run_many(clips)
    assert done.returncode == 1, done.stdout + done.stderr  # the broken clip
    assert "FAILED" in done.stdout and "broken" in done.stdout
    assert "8 repaired, 0 skipped, 1 failed" in done.stdout
    assert not (clips / "out" / "broken").exists()
    for k in range(len(CASES)):
        name = f"clip{k}"
        alone = cmotion.repair(clips / "clips" / name, reference=clips / "reference", threads=1)
        written = cmotion.read(clips / "out" / name)
        assert np.array_equal(written.frames, alone.frames), name
        assert np.array_equal(written.masks, alone.masks), name
    # Leftovers of the staging: none.
    assert sorted(os.listdir(clips / "out")) == [f"clip{k}" for k in range(len(CASES))]

    stamp = (clips / "out" / "clip0" / "run.json").stat().st_mtime_ns
    again = run_many(clips)
    assert "8 already done, 1 to repair" in again.stdout, again.stdout
    assert "0 repaired, 8 skipped, 1 failed" in again.stdout
    assert (clips / "out" / "clip0" / "run.json").stat().st_mtime_ns == stamp
