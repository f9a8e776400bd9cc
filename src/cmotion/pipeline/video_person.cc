#include "cmotion/pipeline/video_person.h"

#include <algorithm>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"

namespace cmotion {

VideoTracks TrackVideo(const ClipSource& clip, const VideoTrackOptions& options,
                       const std::function<void(int, int)>& progress) {
  const int n = clip.frames();
  const int from = options.from, to = options.to < 0 ? n - 1 : options.to;
  if (from < 0 || to >= n || from > to) {
    throw InputError(options.range_flag, "frames " + std::to_string(from) + "-" +
                                             std::to_string(to) + " are not within the video's 0-" +
                                             std::to_string(n - 1));
  }
  if (to - from + 1 < 2) throw InputError(options.range_flag, "needs at least two frames");
  SilhouetteOptions so = options.silhouettes;
  VideoTracks out;
  out.from = from;
  out.to = to;
  out.size = clip.size();
  out.fps = clip.fps();
  if (so.method == BackgroundMethod::kMedian && so.background.empty()) {
    // The background from frames spread over the whole clip.
    so.background = ClipMedian(clip, so.median_samples);
  }
  // The model runs over more than the range where that helps: MOG2 and KNN
  // learn from the whole clip (they classify with learning off), ViBe
  // warms up on the frames just before the range and runs on through them.
  const int frames = to - from + 1;
  const bool whole = so.method == BackgroundMethod::kMog2 || so.method == BackgroundMethod::kKnn;
  const int start = so.method == BackgroundMethod::kVibe ? std::max(0, from - so.warmup_frames)
                    : whole                              ? 0
                                                         : from;
  const int end = whole ? n - 1 : to;
  ForegroundStream stream(so, end - start + 1);
  if (so.method != BackgroundMethod::kMedian) {
    clip.ForEach([&](int i, const cv::Mat& f) {
      if (i >= start) stream.Learn(i - start, f);
      return i < end;
    });
  }
  PersonTracker tracker(options.tracks, from);
  const cv::Mat none = cv::Mat::zeros(clip.size(), CV_8UC1);
  int next = from;
  const int first_applied = whole ? from : start;
  clip.ForEach([&](int i, const cv::Mat& f) {
    if (i < first_applied) return true;
    const cv::Mat fg = stream.Apply(f);
    if (i < from) return true;
    for (; next < i; ++next) tracker.Add(none);  // absent from a folder
    tracker.Add(fg);
    ++next;
    if (progress) progress(i - from + 1, frames);
    return i < to;
  });
  for (; next <= to; ++next) tracker.Add(none);
  out.tracks = tracker.Finish();
  return out;
}

VideoPerson ChoosePerson(const ClipSource& clip, const VideoTracks& tracks, int track_id,
                         cv::Point seed, int min_frames) {
  VideoPerson p;
  const PersonTrack& track =
      ChooseTrack(tracks.tracks, tracks.from, tracks.to, track_id, seed, &p.why);
  p.track_id = track.id;
  p.tracks = static_cast<int>(tracks.tracks.size());
  const int lo = std::max(tracks.from, track.first), hi = std::min(tracks.to, track.last());
  for (int i = lo; i <= hi; ++i) {
    if (!track.at(i).clean()) p.flaws.emplace_back(i, track.at(i).flaw);
  }
  // A point names the person in the range's first frame: the run starts
  // there. A track named by id (or the default) is its longest clean run: a
  // walker who enters the picture is cut by its edge at the first frames.
  if (track_id < 0 && seed.x >= 0 && seed.y >= 0) {
    p.first = lo;
    p.last = lo - 1;
    while (p.last + 1 <= hi && track.at(p.last + 1).clean()) ++p.last;
  } else {
    const auto run = track.LongestCleanRun(tracks.from, tracks.to);
    p.first = run.first;
    p.last = run.second;
  }
  const int length = p.last - p.first + 1;
  if (length < min_frames) {
    const std::string flag = track_id >= 0 ? "--track-id" : seed.x >= 0 ? "--track" : "--reference";
    std::string why = "track " + std::to_string(track.id) + " is one whole person in only " +
                      std::to_string(std::max(0, length)) + " frames from frame " +
                      std::to_string(p.first);
    if (p.last + 1 <= hi) {
      why += " (frame " + std::to_string(p.last + 1) + ": " + track.at(p.last + 1).flaw + ")";
    }
    throw InputError(flag, why + "; at least " + std::to_string(min_frames) + " are needed");
  }
  clip.ForEach([&](int i, const cv::Mat& f) {
    if (i >= p.first) {
      p.frames.push_back(f.clone());
      p.masks.push_back(track.FullMask(i, clip.size()));
    }
    return i < p.last;
  });
  CMOTION_CHECK_EQ(static_cast<int>(p.frames.size()), length);
  return p;
}

}  // namespace cmotion
