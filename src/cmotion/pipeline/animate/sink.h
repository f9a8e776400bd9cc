// animate's sink: the frames made a few at a time on several threads and
// handed to the caller in order, as each is ready (the sink's writing
// overlaps the making of the next ones), with what the run learns of each.
#pragma once

#include <functional>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate/result.h"

namespace cmotion {

struct MadeFrame;  // animate/frame.h

/// Receives each output frame as it is made: its index (0, 1, … in order),
/// the frame (CV_8UC4) and the person's mask (CV_8UC1 0/255).
using FrameSink = std::function<void(int, const cv::Mat&, const cv::Mat&)>;

/// Frames 0 .. `frames` - 1 made by `make`, `threads` at a time (a window
/// of 3 a thread ahead of the sink), handed to `sink` in order and
/// `progress` (may be empty) told (done, total) after each; `result` gets
/// each frame's check, where the person leaves the picture, and the parts'
/// seconds. The output does not depend on the thread count, and at most a
/// window of frames is held.
void StreamFrames(int frames, int threads, const std::function<MadeFrame(int)>& make,
                  const FrameSink& sink, const std::function<void(int, int)>& progress,
                  AnimateResult* result);

}  // namespace cmotion
