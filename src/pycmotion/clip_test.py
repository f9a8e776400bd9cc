"""cmotion.synth, read and write against `cmotion synth` and the folders
the commands write."""

import json

import numpy as np
import pytest

import cmotion
from conftest import cli_error

SMALL = dict(size="120x100", frames=6)


def test_synth_is_the_cli_synth_byte_for_byte(cli, tmp_path):
    cli("synth", "--motion", "wave", "--body", "stocky", "--frames", 6, "--size", "120x100",
        "--speed", 1.5, "--output", tmp_path / "cli", "-q")
    clip = cmotion.synth("wave", "stocky", frames=6, size="120x100", speed=1.5)
    disk = cmotion.read(tmp_path / "cli")
    assert clip.frames.shape == (6, 100, 120, 3) and clip.masks.shape == (6, 100, 120)
    assert np.array_equal(clip.frames, disk.frames)
    assert np.array_equal(clip.masks, disk.masks)
    assert clip.meta == json.loads((tmp_path / "cli" / "meta.json").read_text())
    hip = np.array([f["joints"]["hip_0"] for f in clip.meta["frames"]])
    assert np.allclose(clip.joints["hip_0"], hip)


def test_synth_defaults_are_the_cli_defaults(cli, tmp_path):
    cli("synth", "--frames", 3, "--output", tmp_path / "cli", "-q")
    clip = cmotion.synth(frames=3)
    assert np.array_equal(clip.frames, cmotion.read(tmp_path / "cli").frames)
    assert clip.meta == json.loads((tmp_path / "cli" / "meta.json").read_text())


def test_transparent_background_gives_bgra(cli, tmp_path):
    clip = cmotion.synth(background="transparent", **SMALL)
    assert clip.frames.shape[-1] == 4
    assert np.array_equal(clip.frames[..., 3], clip.masks)


@pytest.mark.parametrize("flags, options", [
    (["--frames", "0"], dict(frames=0)),
    (["--size", "10"], dict(size="10")),
    (["--motion", "moonwalk"], dict(motion="moonwalk")),
    (["--background", "striped"], dict(background="striped")),
])
def test_errors_are_the_cli_messages(cli, tmp_path, flags, options):
    expected = cli_error(cli("synth", *flags, "--output", tmp_path / "o", check=False))
    with pytest.raises(ValueError) as raised:
        cmotion.synth(**options)
    assert str(raised.value) == expected


def test_unknown_and_mistyped_options_are_refused():
    with pytest.raises(ValueError, match=r"unknown option of synth \(did you mean speed\?\)"):
        cmotion.synth(sped=2)
    with pytest.raises(ValueError, match="--frames: expected an integer, got str"):
        cmotion.synth(frames="4")


def test_missing_files_raise_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        cmotion.correspond(str(tmp_path / "no.png"), str(tmp_path / "no.png"))


def test_write_then_read_gives_the_same_frames(cli, tmp_path):
    clip = cmotion.synth(**SMALL)
    cmotion.write(tmp_path / "out", clip, report={"command": "test"})
    back = cmotion.read(tmp_path / "out")
    assert np.array_equal(back.frames, clip.frames)
    assert np.array_equal(back.masks, clip.masks)
    assert json.loads((tmp_path / "out" / "run.json").read_text()) == {"command": "test"}
    # The folder is the commands' own: eval reads it.
    cli("synth", "--frames", 6, "--size", "120x100", "--output", tmp_path / "truth", "-q")
    scores = json.loads(cli("eval", "--pred", tmp_path / "out", "--truth", tmp_path / "truth",
                            "--json").stdout)
    assert scores["mean"]["iou"] == 1.0


def test_progress_is_called():
    seen = []
    cmotion.synth(progress=lambda done, total: seen.append((done, total)), **SMALL)
    assert seen and seen[-1] == (6, 6)
