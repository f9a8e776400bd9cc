"""cmotion: animate a person in a photo with a reference motion, and repair the
missing frames of a person in a clip (Tang et al. 2013), on numpy arrays.

Images are uint8 arrays as OpenCV reads them: H×W×3 BGR (H×W×4 BGRA where the
person's alpha matters), masks H×W (foreground > 127, or 0/1, or bool); a clip
is N×H×W×C. Keyword options are named as the command line's flags with
underscores (``points=200`` for ``--points 200``, ``no_carve=True`` for
``--no-carve``) and have the same defaults; ``cmotion COMMAND --help`` and
docs/python.md list them. Bad input raises ValueError (a missing file
FileNotFoundError) with the command line's one-line message. The library
runs without the GIL: other Python threads keep running, and runs on
several threads keep their speed. Every long function takes
``progress=callable(done, total)``.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence, Union

import numpy as np

from . import _cmotion

__version__ = _cmotion.__version__

__all__ = [
    "Clip", "Result", "synth", "read", "write", "animate", "animate_frames", "repair",
    "silhouettes", "correspond", "manifold", "evaluate",
]


@dataclass
class Clip:
    """Frames of a person and their masks.

    ``frames``: N×H×W×3 (BGR) or N×H×W×4 (BGRA) uint8; ``masks``: N×H×W uint8
    0/255 (or None); ``joints``: for the figure generator's clips, each named
    joint's N×2 positions (pixels); ``meta``: its meta.json as a dict;
    ``indices``: each frame's number (a folder's frame_NNNN).
    """

    frames: Optional[np.ndarray]
    masks: Optional[np.ndarray] = None
    joints: Dict[str, np.ndarray] = field(default_factory=dict)
    meta: Dict[str, Any] = field(default_factory=dict)
    indices: Optional[List[int]] = None

    def __len__(self) -> int:
        return len(self.masks if self.frames is None else self.frames)


@dataclass
class Result:
    """What animate and repair give: ``frames`` (animate: N×H×W×4 BGRA
    uint8, the person's alpha; repair: N×H×W×3 BGR, the good frames as they
    were), ``masks`` N×H×W uint8 0/255, ``report`` the run.json the command
    line writes, as a dict."""

    frames: np.ndarray
    masks: np.ndarray
    report: Dict[str, Any]

    def __len__(self) -> int:
        return len(self.frames)


PathLike = Union[str, os.PathLike]
Progress = Optional[Callable[[int, int], Any]]


def synth(motion: str = "walk", body: str = "adult", frames: int = 40, **options) -> Clip:
    """The figure generator (``cmotion synth``): ``body`` performing
    ``motion`` for ``frames`` frames, with its ground truth.

    Options as ``cmotion synth``'s flags: size="360x300", root_from=None,
    speed=1, phase=0, period=24, travel=1, stature=0,
    background="textured" (or "plain", "transparent"), no_pattern=False,
    progress=None. The frames are those ``cmotion synth --output DIR``
    writes as frame_NNNN.png (BGR; BGRA on a transparent background).
    """
    out = _cmotion.synth(motion=motion, body=body, frames=frames, **options)
    return Clip(out["frames"], out["masks"], out["joints"], json.loads(out["meta"]),
                list(range(frames)))


def read(path: PathLike) -> Clip:
    """A frame folder (frame_NNNN.png and mask_NNNN.png, as the commands
    write them; frames as stored, BGR or BGRA) or a video file (BGR)."""
    out = _cmotion.read(os.fspath(path))
    return Clip(out["frames"], out["masks"], indices=out["indices"])


def write(output: PathLike, frames: Union[np.ndarray, Clip, Result], masks=None, *,
          report: Optional[Dict[str, Any]] = None, fps: float = 10, force: bool = False,
          threads: int = 0) -> None:
    """Writes frames as the commands do: a folder (frame_NNNN.png with the
    person's alpha, mask_NNNN.png, run.json from ``report``; staged and moved
    into place whole) or an .mp4/.avi/.gif file. A Clip or Result brings
    its own masks (and report)."""
    if isinstance(frames, (Clip, Result)):
        if masks is None:
            masks = frames.masks
        if report is None and isinstance(frames, Result):
            report = frames.report
        frames = frames.frames
    run_json = json.dumps(report) if report is not None else ""
    _cmotion.write(os.fspath(output), frames, masks, run_json, float(fps), force, threads)


def _reference_args(reference) -> Dict[str, Any]:
    """The reference as the C++ side takes it: a path, or masks (and frames)."""
    if isinstance(reference, Clip):
        if reference.masks is None:
            raise ValueError("reference: the clip has no masks")
        return {"reference_masks": reference.masks, "reference_frames": reference.frames}
    if isinstance(reference, (str, os.PathLike)):
        return {"reference": os.fspath(reference)}
    return {"reference_masks": reference}


def animate(image, mask=None, reference=None, **options) -> Result:
    """Animates the person of the photo ``image`` (an H×W×3 BGR or H×W×4 BGRA
    array, or a file) with the motion of ``reference``, as ``cmotion
    animate`` does.

    ``mask``: the person's mask (array or file); without it, ``bbox``
    "X,Y,W,H", the image's alpha, or the detectors find the person.
    ``reference``: a Clip (its masks, and its frames' colours), a list or
    N×H×W array of masks, or a path (a folder of masks, or a video or
    folder of frames whose person is extracted: reference_range="A-B",
    track="X,Y", track_id=N, segmentation="vibe", reference_background).
    Options as the flags of ``cmotion animate`` (points=200,
    background="inpaint", synthesis="lever", start=0 or "auto", speed=1,
    travel=1, frames=0, canvas="photo", no_carve=False, threads=0, ...).
    Returns a Result whose report is the run.json the command writes.
    """
    if reference is None:
        raise ValueError("--reference: is required")
    out = _cmotion.animate(image, mask, **_reference_args(reference), **options)
    return Result(out["frames"], out["masks"], json.loads(out["report"]))


def animate_frames(image, mask=None, reference=None, **options) -> Iterator[tuple]:
    """animate() one frame at a time: yields (frame, mask) as each is made,
    holding none of the others (memory flat in the number of frames). The
    report is the generator's return value (``StopIteration.value``)."""
    if reference is None:
        raise ValueError("--reference: is required")
    run = _cmotion.animate_frames(image, mask, **_reference_args(reference), **options)
    try:
        for item in run:
            yield item
    finally:
        run.close()
    return json.loads(run.report())


def repair(frames, masks=None, missing: Union[str, Sequence] = "auto", reference="self",
           method: str = "paper", **options) -> Result:
    """Repairs the missing or damaged frames of a person in a clip, as
    ``cmotion repair`` does.

    ``frames``: a Clip, an N×H×W×3 array or a list of frames (None for a
    frame absent), or a path (a frame folder or a video). ``masks``: the
    person's masks (array, list, or folder); default: the clip's own, else
    extracted against its median. ``missing``: "auto", "20-27[,40-42]" or a
    list of (first, last) pairs. ``reference``: "self" (the person's own
    motion either side of each gap), a Clip, masks, or a path.
    ``method``: paper, hold, linear, flow, xu2008 or ding2007. Options as
    ``cmotion repair``'s flags (context=..., points=200, no_blend=False,
    threads=0, ...). Returns every frame of the clip, the missing filled.
    """
    if isinstance(missing, (list, tuple)):
        missing = ",".join(f"{m}-{m}" if isinstance(m, int) else f"{m[0]}-{m[1]}"
                           for m in missing)
    if isinstance(frames, Clip):
        if masks is None:
            masks = frames.masks
        frames = frames.frames
    if isinstance(frames, os.PathLike):
        frames = os.fspath(frames)
    if isinstance(masks, os.PathLike):
        masks = os.fspath(masks)
    ref = {"reference": "self"} if isinstance(reference, str) and reference == "self" \
        else _reference_args(reference)
    out = _cmotion.repair(frames, masks, missing, method, **ref, **options)
    return Result(out["frames"], out["masks"], json.loads(out["report"]))


def silhouettes(video: PathLike, all: bool = True, **options) -> List[Dict[str, Any]]:
    """The people of a static-camera video or frame folder, as ``cmotion
    silhouettes`` tracks them. With ``all``: every track, as a dict (id,
    first, last, clean, clean_frames, longest_clean, box, flaws, masks: the
    track's frames first..last as full-frame N×H×W masks). Without: the one
    person chosen (track="X,Y" in frame from_, track_id=N, else the longest
    clean run), with its ``frames`` too. Options: method="vibe", from_=0,
    to=-1, threshold=0, min_area=150, max_jump, background (a clean plate
    file), progress."""
    return _cmotion.silhouettes(os.fspath(video), all, **options)


def correspond(mask_a, mask_b, points: int = 200, frame_a=None, frame_b=None) -> Dict[str, np.ndarray]:
    """The two silhouettes' contour correspondence (``cmotion correspond``,
    the paper's Fig. 4): contour_a, contour_b (n×2), targets (contour a's
    points' matches on b, n×2), target_arc, assignment (eq. 1), corrected
    (eq. 4), error_matches (eq. 3) and swapped (crossed limbs) as indices.
    With both frames (colour images), their colours join the matching."""
    return _cmotion.correspond(mask_a, mask_b, points, frame_a, frame_b)


def manifold(masks, points: int = 200, dims: int = 6, feature: str = "window") -> Dict[str, Any]:
    """The contour manifold of a motion's masks (``cmotion manifold``, Fig. 5):
    embedding (dims × frames·points, column t·points + i), trajectories and
    back_projected (frames × points × 2), objective, kappa."""
    if isinstance(masks, Clip):
        masks = masks.masks
    return _cmotion.manifold(masks, points, dims, feature)


def evaluate(pred_masks, truth_masks, pred_frames=None, truth_frames=None,
             tolerance: float = 2.0) -> Dict[str, Any]:
    """Scores predicted masks (and frames) against the truth, as ``cmotion
    eval --json``: per frame and mean IoU, Dice, the paper's accuracy,
    boundary F (within ``tolerance`` px), areas and the texture error."""
    return _cmotion.evaluate(pred_masks, truth_masks, pred_frames, truth_frames, float(tolerance))
