#!/usr/bin/env python3
"""Repairs every clip of a folder (or a list of clips) on a Dask cluster: one
task per clip, each clip's output written atomically (staged, then moved into
place whole), a failed clip named while the others are kept, and a rerun
skipping the clips already done.

    # on this machine (a LocalCluster, one worker per core):
    PYTHONPATH=build/python python3 examples/repair_many.py CLIPS_DIR --output OUT \\
        --reference REFERENCE_MASKS --missing auto

    # on a running cluster (`dask scheduler` on one machine, `dask worker
    # tcp://HOST:8786` on each; every worker must `import cmotion`):
    python3 examples/repair_many.py CLIPS_DIR --output OUT --scheduler tcp://HOST:8786

A clip is a frame folder (frame_NNNN.png; a number absent is a missing frame)
or a video file; its output is OUT/NAME/ (frame_NNNN.png, mask_NNNN.png,
run.json) as `cmotion repair --output OUT/NAME` writes it. The inputs, the
reference and OUT must be reachable at the same paths from every worker (a
shared file system). Exit status: 0 when every clip is repaired, 1 when any
failed (each failure is listed with its error).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Dict, List, Optional, Tuple

VIDEO_SUFFIXES = {".mp4", ".avi", ".mov", ".mkv", ".gif", ".webm"}


def find_clips(inputs: List[str]) -> List[Path]:
    """The clips named: each input that is itself a clip (a video file, or
    a folder holding frame images), else every clip inside the folder."""
    clips: List[Path] = []
    for name in inputs:
        path = Path(name)
        if is_clip(path):
            clips.append(path)
        elif path.is_dir():
            clips.extend(sorted(p for p in path.iterdir() if is_clip(p)))
        else:
            raise SystemExit(f"repair_many: {path}: is neither a clip nor a folder of clips")
    names = [c.stem for c in clips]
    doubled = sorted({n for n in names if names.count(n) > 1})
    if doubled:
        raise SystemExit(f"repair_many: two clips would be written to one output: {doubled}")
    return clips


def is_clip(path: Path) -> bool:
    if path.is_file():
        return path.suffix.lower() in VIDEO_SUFFIXES
    return path.is_dir() and any(p.suffix.lower() == ".png" for p in path.iterdir())


def output_of(clip: Path, output: Path) -> Path:
    return output / clip.stem


def is_done(target: Path) -> bool:
    """An output is done once it is in place with its run.json (written last,
    and moved into place with the rest)."""
    return (target / "run.json").is_file()


def repair_one(clip: str, target: str, options: Dict) -> Tuple[str, int, float]:
    """The task run on a worker: repairs `clip` and writes `target`.
    Returns (clip, frames repaired, seconds)."""
    import cmotion  # on the worker

    start = time.monotonic()
    result = cmotion.repair(clip, **options)
    cmotion.write(target, result, threads=options.get("threads", 1))
    repaired = len(result.report["missing"])
    return clip, repaired, time.monotonic() - start


def make_client(scheduler: Optional[str], workers: int, threads_per_worker: int):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=threads_per_worker,
                           processes=True, dashboard_address=None)
    return Client(cluster), cluster


def run(args: argparse.Namespace) -> int:
    from dask.distributed import as_completed

    clips = find_clips(args.inputs)
    output = Path(args.output).resolve()
    output.mkdir(parents=True, exist_ok=True)
    todo = [c for c in clips if not is_done(output_of(c, output))]
    skipped = len(clips) - len(todo)
    print(f"repair_many: {len(clips)} clips, {skipped} already done, {len(todo)} to repair",
          flush=True)
    if not todo:
        return 0
    options = {"missing": args.missing, "reference": args.reference, "method": args.method,
               "threads": args.threads, "quiet": True}
    for pair in args.option or []:
        key, _, value = pair.partition("=")
        options[key] = parse_value(value)
    client, cluster = make_client(args.scheduler, args.workers, args.threads_per_worker)
    failed: List[Tuple[str, str]] = []
    try:
        futures = {}
        for clip in todo:
            f = client.submit(repair_one, str(clip.resolve()), str(output_of(clip, output)),
                              options, key=f"repair-{clip.stem}-{os.getpid()}", retries=0)
            futures[f] = clip
        for future in as_completed(futures):
            clip = futures[future]
            if future.status == "error":
                error = future.exception()
                failed.append((str(clip), f"{type(error).__name__}: {error}"))
                print(f"repair_many: FAILED {clip}: {type(error).__name__}: {error}", flush=True)
            else:
                _, repaired, seconds = future.result()
                print(f"repair_many: {clip.name}: {repaired} frames repaired in {seconds:.1f} s",
                      flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    done = len(todo) - len(failed)
    print(f"repair_many: {done} repaired, {skipped} skipped, {len(failed)} failed", flush=True)
    for clip, error in failed:
        print(f"repair_many: failed: {clip}: {error}", file=sys.stderr)
    return 1 if failed else 0


def parse_value(text: str):
    """A --option value as Python: an int, a float, True/False, else text."""
    if text in ("True", "False"):
        return text == "True"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def main(argv: Optional[List[str]] = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+", help="clips, or folders of clips")
    p.add_argument("--output", required=True, help="folder of the repaired clips (OUT/NAME/)")
    p.add_argument("--reference", default="self",
                   help="the reference motion (as cmotion repair's --reference; default self)")
    p.add_argument("--missing", default="auto", help="as cmotion repair's --missing")
    p.add_argument("--method", default="paper", help="as cmotion repair's --method")
    p.add_argument("--option", action="append", metavar="NAME=VALUE",
                   help="another option of cmotion.repair (e.g. context=3), repeatable")
    p.add_argument("--threads", type=int, default=1, help="threads per clip (default 1)")
    p.add_argument("--scheduler", help="address of a running Dask scheduler "
                                       "(default: a LocalCluster on this machine)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                   help="LocalCluster: worker processes (default: one per core)")
    p.add_argument("--threads-per-worker", type=int, default=1,
                   help="LocalCluster: clips each worker repairs at once (default 1)")
    return run(p.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
