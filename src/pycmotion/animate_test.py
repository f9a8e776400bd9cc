"""cmotion.animate and animate_frames against `cmotion animate`: the same
frames, masks and run.json (timings and paths aside)."""

import json
import threading
import time

import numpy as np
import pytest

import cmotion
from conftest import cli_error

SIZE = "160x140"


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    """A photo (the stocky figure's first frame) and a reference (the adult's
    walk), as arrays and as the folders the CLI reads."""
    root = tmp_path_factory.mktemp("animate")
    photo = cmotion.synth("walk", "stocky", frames=1, size=SIZE)
    reference = cmotion.synth("walk", "adult", frames=10, size=SIZE, background="plain")
    cmotion.write(root / "photo", photo)
    cmotion.write(root / "reference", reference)
    return photo, reference, root


def strip(report):
    """run.json without what differs between runs or names the inputs."""
    report = dict(report)
    for key in ("seconds", "image", "mask", "reference"):
        report.pop(key)
    return report


def cli_animate(cli, root, out, *flags):
    cli("animate", "--image", root / "photo" / "frame_0000.png", "--mask",
        root / "photo" / "mask_0000.png", "--reference", root / "reference", "--output", out,
        "-q", *flags)
    return cmotion.read(out), json.loads((out / "run.json").read_text())


@pytest.mark.parametrize("flags, options", [
    ([], {}),
    (["--speed", "0.5", "--frames", "14", "--canvas", "fit", "--threads", "2"],
     dict(speed=0.5, frames=14, canvas="fit", threads=2)),
    (["--no-carve", "--synthesis", "segments", "--background", "#102030"],
     dict(no_carve=True, synthesis="segments", background="#102030")),
])
def test_animate_is_the_cli_byte_for_byte(cli, case, tmp_path, flags, options):
    photo, reference, root = case
    disk, run = cli_animate(cli, root, tmp_path / "cli", *flags)
    # The photo as it is on disk (BGRA with the person's alpha) and the
    # reference as a Clip (its masks and frames).
    got = cmotion.animate(disk_photo(root), photo.masks[0], reference=reference, **options)
    assert got.frames.shape == disk.frames.shape and got.frames.shape[-1] == 4
    assert np.array_equal(got.frames, disk.frames)
    assert np.array_equal(got.masks, disk.masks)
    assert strip(got.report) == strip(run)


def disk_photo(root):
    return cmotion.read(root / "photo").frames[0]


def test_paths_are_read_as_the_cli_reads_them(cli, case, tmp_path):
    _, _, root = case
    disk, run = cli_animate(cli, root, tmp_path / "cli")
    got = cmotion.animate(str(root / "photo" / "frame_0000.png"),
                          str(root / "photo" / "mask_0000.png"), reference=root / "reference")
    assert np.array_equal(got.frames, disk.frames)
    assert got.report["reference_source"] == run["reference_source"]
    assert got.report["image"] == run["image"]


def test_animate_frames_yields_the_same_frames(case):
    photo, reference, root = case
    whole = cmotion.animate(disk_photo(root), photo.masks[0], reference=reference.masks)
    stream = cmotion.animate_frames(disk_photo(root), photo.masks[0], reference=reference.masks)
    got = list(stream)
    assert len(got) == len(whole)
    for k, (frame, mask) in enumerate(got):
        assert np.array_equal(frame, whole.frames[k]) and np.array_equal(mask, whole.masks[k])


def test_animate_frames_returns_the_report_and_stops_early(case):
    photo, reference, root = case
    gen = cmotion.animate_frames(disk_photo(root), photo.masks[0], reference=reference.masks)
    frames = []
    try:
        while True:
            frames.append(next(gen))
    except StopIteration as stop:
        report = stop.value
    assert report["frames"] == len(frames)
    early = cmotion.animate_frames(disk_photo(root), photo.masks[0], reference=reference.masks)
    next(early)
    early.close()  # the run stops; nothing hangs


def test_errors_are_the_cli_messages(cli, case, tmp_path):
    photo, reference, root = case
    for flags, options in ([["--speed", "50"], dict(speed=50)],
                           [["--synthesis", "rigid"], dict(synthesis="rigid")],
                           [["--start", "x"], dict(start="x")],
                           [["--bogus", "1"], dict(bogus=1)]):
        done = cli("animate", "--image", root / "photo" / "frame_0000.png", "--reference",
                   root / "reference", "--output", tmp_path / "o", *flags, check=False)
        with pytest.raises(ValueError) as raised:
            cmotion.animate(photo.frames[0], photo.masks[0], reference=reference, **options)
        assert str(raised.value) == cli_error(done)


def test_the_gil_is_released(case):
    """Python threads keep running while the library works."""
    photo, reference, root = case
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=tick)
    t.start()
    start = time.monotonic()
    cmotion.animate(photo.frames[0], photo.masks[0], reference=reference, threads=1)
    took = time.monotonic() - start
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < start + took]
    assert len(during) > 0.1 * took / 0.005, (len(during), took)


def test_progress_reaches_the_end(case):
    photo, reference, _ = case
    seen = []
    cmotion.animate(photo.frames[0], photo.masks[0], reference=reference,
                    progress=lambda done, total: seen.append((done, total)))
    assert seen and seen[-1][0] == seen[-1][1] == 10
