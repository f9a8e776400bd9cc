"""cmotion.repair against `cmotion repair`: the same frames, masks and
run.json (timings and paths aside)."""

import json
import shutil

import numpy as np
import pytest

import cmotion
from conftest import cli_error

SIZE = "160x140"
GAP = range(6, 9)


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    """A 20-frame clip of the stocky figure with frames 6-8 absent, and the
    adult's walk as the reference, as arrays and folders."""
    root = tmp_path_factory.mktemp("repair")
    clip = cmotion.synth("walk", "stocky", frames=20, size=SIZE)
    reference = cmotion.synth("walk", "adult", frames=20, size=SIZE, background="plain")
    cmotion.write(root / "clip", clip)
    for k in GAP:
        (root / "clip" / f"frame_{k:04d}.png").unlink()
        (root / "clip" / f"mask_{k:04d}.png").unlink()
    cmotion.write(root / "reference", reference)
    return clip, reference, root


def strip(report):
    report = dict(report)
    for key in ("seconds", "video", "masks", "reference"):
        report.pop(key)
    for gap in report["gaps"]:
        gap.pop("seconds")
    return report


def cli_repair(cli, root, out, *flags, reference=None):
    cli("repair", "--video", root / "clip", "--missing", "auto", "--reference",
        reference or root / "reference", "--output", out, "-q", *flags)
    return cmotion.read(out), json.loads((out / "run.json").read_text())


@pytest.mark.parametrize("method, flags, options", [
    ("paper", [], {}),
    ("paper", ["--context", "1", "--no-blend", "--threads", "2"],
     dict(context=1, no_blend=True, threads=2)),
    ("linear", [], {}),
])
def test_repair_is_the_cli_byte_for_byte(cli, case, tmp_path, method, flags, options):
    clip, reference, root = case
    disk, run = cli_repair(cli, root, tmp_path / "cli", "--method", method, *flags)
    got = cmotion.repair(root / "clip", reference=root / "reference", method=method, **options)
    assert np.array_equal(got.frames, disk.frames)
    assert np.array_equal(got.masks, disk.masks)
    assert strip(got.report) == strip(run)
    assert [m["index"] for m in got.report["missing"]] == list(GAP)


def test_arrays_give_what_the_folders_give(cli, case, tmp_path):
    clip, reference, root = case
    disk, run = cli_repair(cli, root, tmp_path / "cli")
    frames = [None if k in GAP else clip.frames[k] for k in range(len(clip))]
    masks = [None if k in GAP else clip.masks[k] for k in range(len(clip))]
    got = cmotion.repair(frames, masks, reference=reference, missing="6-8")
    assert np.array_equal(got.frames, disk.frames)
    assert np.array_equal(got.masks, disk.masks)


def test_self_reference(cli, case, tmp_path):
    _, _, root = case
    disk, run = cli_repair(cli, root, tmp_path / "cli", reference="self")
    got = cmotion.repair(root / "clip", reference="self")
    assert np.array_equal(got.frames, disk.frames)
    assert strip(got.report) == strip(run)


def test_errors_are_the_cli_messages(cli, case, tmp_path):
    _, _, root = case
    for flags, options in ([["--context", "50"], dict(context=50)],
                           [["--linear-mix", "0.5,0.2"], dict(linear_mix=(0.5, 0.2))],
                           [["--contxt", "2"], dict(contxt=2)]):
        done = cli("repair", "--video", root / "clip", "--missing", "auto", "--reference",
                   root / "reference", "--output", tmp_path / "o", *flags, check=False)
        with pytest.raises(ValueError) as raised:
            cmotion.repair(root / "clip", reference=root / "reference", **options)
        assert str(raised.value) == cli_error(done)
    with pytest.raises(FileNotFoundError):
        cmotion.repair(root / "no-such-clip")
