"""cmotion.silhouettes against `cmotion silhouettes` on a clip of the
figure walking in front of a still background."""

import json
import shutil

import numpy as np
import pytest

import cmotion


@pytest.fixture(scope="module")
def video(tmp_path_factory):
    root = tmp_path_factory.mktemp("people")
    clip = cmotion.synth("walk", "adult", frames=20, size="200x150")
    cmotion.write(root / "clip", clip)
    frames = root / "frames"
    frames.mkdir()
    for k in range(20):  # the frames alone: the people are found
        shutil.copy(root / "clip" / f"frame_{k:04d}.png", frames / f"frame_{k:04d}.png")
    return frames


@pytest.mark.parametrize("method", ["vibe", "median"])
def test_all_tracks_are_the_cli_tracks(cli, video, tmp_path, method):
    cli("silhouettes", "--input", video, "--all", "--method", method, "--output",
        tmp_path / "cli", "-q")
    listed = json.loads((tmp_path / "cli" / "tracks.json").read_text())["tracks"]
    tracks = cmotion.silhouettes(video, all=True, method=method)
    assert len(tracks) == len(listed) >= 1
    for got, disk in zip(tracks, listed):
        assert (got["id"], got["first"], got["last"]) == (disk["id"], disk["first"], disk["last"])
        assert got["clean_frames"] == disk["clean_frames"]
        assert list(got["box"]) == disk["box"]
        written = cmotion.read(tmp_path / "cli" / f"track_{disk['id']:03d}")
        for i, k in enumerate(written.indices):
            assert np.array_equal(got["masks"][k - got["first"]], written.masks[i])


def test_the_chosen_person_is_the_cli_one(cli, video, tmp_path):
    cli("silhouettes", "--input", video, "--output", tmp_path / "cli", "-q")
    run = json.loads((tmp_path / "cli" / "run.json").read_text())
    (person,) = cmotion.silhouettes(video, all=False)
    assert (person["first"], person["last"]) == (run["first"], run["last"])
    assert person["chosen"] == run["chosen"]
    written = cmotion.read(tmp_path / "cli")
    assert np.array_equal(person["masks"], written.masks)
    assert np.array_equal(person["frames"], written.frames)


def test_bad_options_are_refused(video):
    with pytest.raises(ValueError, match="--all: writes every track"):
        cmotion.silhouettes(video, all=True, track_id=0)
    with pytest.raises(ValueError, match="unknown option of silhouettes"):
        cmotion.silhouettes(video, methd="vibe")
