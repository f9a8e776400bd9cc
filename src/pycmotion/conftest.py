"""Shared fixtures of the module's tests: the command-line binary (the
tests compare the module with it) and a scratch folder."""

import os
import subprocess
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent


def _binary() -> Path:
    given = os.environ.get("CMOTION_BIN")
    if given:
        return Path(given)
    return HERE.parents[1] / "build" / "src" / "cmotion" / "cmotion"


@pytest.fixture(scope="session")
def cli():
    """run(*args) runs `cmotion ARGS -q`-style commands and returns the
    completed process (stdout and stderr as text); it fails the test on a
    non-zero exit unless check=False."""
    binary = _binary()
    assert binary.exists(), f"{binary}: build cmotion first (or set CMOTION_BIN)"

    def run(*args, check=True):
        done = subprocess.run([str(binary), *map(str, args)], capture_output=True, text=True)
        if check:
            assert done.returncode == 0, f"cmotion {' '.join(map(str, args))}: {done.stderr}"
        return done

    return run


def cli_error(done) -> str:
    """The one-line message of a failed command, without 'cmotion CMD: error: '."""
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    return lines[0].split(": error: ", 1)[1]
