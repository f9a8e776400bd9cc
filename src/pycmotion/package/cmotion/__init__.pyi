# Type stubs of the cmotion package (docs/python.md describes every function).
import os
from dataclasses import dataclass
from typing import Any, Callable, Dict, Generator, List, Optional, Sequence, Tuple, Union

import numpy as np

__version__: str

PathLike = Union[str, os.PathLike]
Progress = Optional[Callable[[int, int], Any]]
Images = Union[np.ndarray, Sequence[Optional[np.ndarray]]]

@dataclass
class Clip:
    frames: Optional[np.ndarray]
    masks: Optional[np.ndarray] = ...
    joints: Dict[str, np.ndarray] = ...
    meta: Dict[str, Any] = ...
    indices: Optional[List[int]] = ...
    def __len__(self) -> int: ...

@dataclass
class Result:
    frames: np.ndarray
    masks: np.ndarray
    report: Dict[str, Any]
    def __len__(self) -> int: ...

Reference = Union[Clip, Images, PathLike]

def synth(motion: str = ..., body: str = ..., frames: int = ..., *, size: str = ...,
          root_from: Optional[str] = ..., speed: float = ..., phase: float = ...,
          period: float = ..., travel: float = ..., stature: float = ...,
          background: str = ..., no_pattern: bool = ..., progress: Progress = ...) -> Clip: ...
def read(path: PathLike) -> Clip: ...
def write(output: PathLike, frames: Union[np.ndarray, Clip, Result],
          masks: Optional[Images] = ..., *, report: Optional[Dict[str, Any]] = ...,
          fps: float = ..., force: bool = ..., threads: int = ...) -> None: ...
def animate(image: Union[np.ndarray, PathLike], mask: Union[np.ndarray, PathLike, None] = ...,
            reference: Reference = ..., *, progress: Progress = ..., **options: Any) -> Result: ...
def animate_frames(image: Union[np.ndarray, PathLike],
                   mask: Union[np.ndarray, PathLike, None] = ..., reference: Reference = ...,
                   *, progress: Progress = ...,
                   **options: Any) -> Generator[Tuple[np.ndarray, np.ndarray], None,
                                                Dict[str, Any]]: ...
def repair(frames: Union[Clip, Images, PathLike], masks: Union[Images, PathLike, None] = ...,
           missing: Union[str, Sequence[Union[int, Tuple[int, int]]]] = ...,
           reference: Union[str, Reference] = ..., method: str = ..., *,
           progress: Progress = ..., **options: Any) -> Result: ...
def silhouettes(video: PathLike, all: bool = ..., *, method: str = ..., track: str = ...,
                track_id: int = ..., from_: int = ..., to: int = ..., threshold: float = ...,
                min_area: int = ..., max_jump: float = ..., background: str = ...,
                progress: Progress = ...) -> List[Dict[str, Any]]: ...
def correspond(mask_a: Union[np.ndarray, PathLike], mask_b: Union[np.ndarray, PathLike],
               points: int = ..., frame_a: Union[np.ndarray, PathLike, None] = ...,
               frame_b: Union[np.ndarray, PathLike, None] = ...) -> Dict[str, np.ndarray]: ...
def manifold(masks: Union[Clip, Images], points: int = ..., dims: int = ...,
             feature: str = ...) -> Dict[str, Any]: ...
def evaluate(pred_masks: Images, truth_masks: Images, pred_frames: Optional[Images] = ...,
             truth_frames: Optional[Images] = ..., tolerance: float = ...) -> Dict[str, Any]: ...
