// People in a video (or a folder of frames without masks): the foreground
// of frames A..B against a background model, every person tracked
// (segment/tracks.h), and the one a caller wants taken out as a reference
// motion. The video is read in passes; only the tracks' cropped masks are
// held, and the chosen person's frames.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/clip_source.h"
#include "cmotion/segment/silhouettes.h"
#include "cmotion/segment/tracks.h"

namespace cmotion {

struct VideoTrackOptions {
  SilhouetteOptions silhouettes;
  TrackAllOptions tracks;
  /// Frames from..to of the video, inclusive (to -1: its last).
  int from = 0, to = -1;
  /// The flag named when the range is wrong.
  std::string range_flag = "--reference-range";
};

struct VideoTracks {
  std::vector<PersonTrack> tracks;
  int from = 0, to = 0;
  cv::Size size;
  double fps = 25;
};

/// Every person in frames from..to of `clip`. kMedian's background is the
/// median of frames sampled over the whole clip (people who cross the
/// scene are not in it). Throws InputError naming options.range_flag when
/// the range lies outside the clip. `progress` (may be empty): (done,
/// total) over the frames segmented.
VideoTracks TrackVideo(const ClipSource& clip, const VideoTrackOptions& options,
                       const std::function<void(int, int)>& progress = {});

/// The person a user asked for (ChooseTrack: --track-id, --track X,Y in
/// frame `from`, else the longest clean run) as a reference motion.
struct VideoPerson {
  int track_id = -1;
  std::string why;  // how the track was chosen
  /// The video frames used, first..last: the chosen track's longest clean
  /// run in the range (named by --track: from where it is first in the
  /// range to its first flaw).
  int first = 0, last = -1;
  std::vector<cv::Mat> masks;   // full-frame CV_8UC1 0/255
  std::vector<cv::Mat> frames;  // CV_8UC3
  /// The chosen track's flaws in the range: (frame, why).
  std::vector<std::pair<int, std::string>> flaws;
  int tracks = 0;  // people tracked in the range
};

/// Throws InputError (--track, --track-id or --reference) when nobody
/// fits, or the person's clean run is shorter than `min_frames`.
VideoPerson ChoosePerson(const ClipSource& clip, const VideoTracks& tracks, int track_id,
                         cv::Point seed, int min_frames = 2);

}  // namespace cmotion
