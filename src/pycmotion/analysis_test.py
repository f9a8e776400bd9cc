"""cmotion.correspond, manifold and evaluate against the commands' --json."""

import json

import numpy as np
import pytest

import cmotion


@pytest.fixture(scope="module")
def walk(tmp_path_factory):
    folder = tmp_path_factory.mktemp("walk")
    clip = cmotion.synth("walk", frames=8, size="160x140")
    cmotion.write(folder / "clip", clip)
    return clip, folder / "clip"


def test_correspond_is_the_cli(cli, walk, tmp_path):
    clip, folder = walk
    a, b = folder / "mask_0001.png", folder / "mask_0005.png"
    out = json.loads(cli("correspond", a, b, "--points", 120, "--output", tmp_path / "c.png",
                         "--json").stdout)
    got = cmotion.correspond(clip.masks[1], clip.masks[5], points=120)
    pairs = np.hstack([got["contour_a"], got["targets"]])
    assert np.array_equal(pairs, np.array(out["pairs"]))
    assert list(got["error_matches"]) == out["error_matches"]
    assert list(got["assignment"]) == out["assignment"]
    assert list(got["corrected"]) == out["corrected"]
    assert np.array_equal(got["target_arc"].ravel(), np.array(out["target_arc"]))
    # Paths are read as the CLI reads them.
    by_path = cmotion.correspond(str(a), str(b), points=120)
    assert np.array_equal(by_path["targets"], got["targets"])


def test_manifold_is_the_cli(cli, walk, tmp_path):
    clip, folder = walk
    out = json.loads(cli("manifold", "--reference", folder, "--points", 60, "--dims", 3,
                         "--output", tmp_path / "m.png", "--json", "-q").stdout)
    got = cmotion.manifold(clip, points=60, dims=3)
    assert got["frames"] == out["frames"] == 8 and got["points"] == out["points"] == 60
    assert np.array_equal(got["embedding"], np.array(out["embedding"]))
    assert np.array_equal(got["back_projected"], np.array(out["back_projected"]))
    assert got["kappa"] == out["kappa"]


def test_evaluate_is_the_cli(cli, walk, tmp_path):
    clip, folder = walk
    other = cmotion.synth("walk", frames=8, size="160x140", speed=1.1)
    cmotion.write(tmp_path / "pred", other)
    out = json.loads(cli("eval", "--pred", tmp_path / "pred", "--truth", folder, "--json").stdout)
    got = cmotion.evaluate(other.masks, clip.masks, other.frames, clip.frames)
    assert got["mean"] == out["mean"]
    assert got["worst"] == out["worst"]
    assert [f["iou"] for f in got["frames"]] == [f["iou"] for f in out["frames"]]
    assert got["mean"]["iou"] < 1


def test_masks_may_be_bool_or_zero_one(walk):
    clip, _ = walk
    m = clip.masks[2]
    same = cmotion.evaluate([m > 0, (m > 0).astype(np.uint8)], [m, m])
    assert same["mean"]["iou"] == 1.0
