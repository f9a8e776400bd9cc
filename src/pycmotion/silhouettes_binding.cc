// cmotion.silhouettes: the people of a static-camera video, as
// `cmotion silhouettes` finds them (every track with all=True, else the one
// person chosen), in memory.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/reference_input.h"
#include "cmotion/pipeline/video_person.h"
#include "inputs.h"
#include "options.h"

namespace cmotion::py_module {
namespace {

struct SilhouettesRequest {
  VideoTrackOptions video;
  std::string plate;
  cv::Point seed{-1, -1};
  int track_id = -1;
  bool all = true;
};

// The flags of `cmotion silhouettes` with its defaults and checks ("from"
// is Python's: from_).
SilhouettesRequest SilhouettesOptions(Keywords& k, bool all) {
  SilhouettesRequest r;
  r.all = all;
  SilhouetteOptions& so = r.video.silhouettes;
  TrackAllOptions& to = r.video.tracks;
  so.method = BackgroundMethodByName(k.Get<std::string>("method", "vibe"));
  const std::string track = k.Get<std::string>("track", "");
  if (!track.empty()) r.seed = ParsePoint(track, "--track");
  r.track_id = k.Get("track_id", -1);
  if (all && (r.seed.x >= 0 || r.track_id >= 0))
    throw InputError("--all", "writes every track; leave out --track and --track-id");
  r.video.from = k.Get("from_", 0);
  r.video.to = k.Get("to", -1);
  if (r.video.from < 0) throw InputError("--from", "must be >= 0");
  r.video.range_flag = r.video.to >= 0 ? "--to" : "--from";
  so.threshold = k.Get("threshold", so.threshold);
  if (!(so.threshold >= 0 && so.threshold <= 255))
    throw InputError("--threshold", "must be 0..255");
  to.min_area = k.Get("min_area", to.min_area);
  if (to.min_area < 1 || to.min_area > 100000000)
    throw InputError("--min-area", "must be 1..100000000");
  to.max_jump = k.Get("max_jump", to.max_jump);
  if (!(to.max_jump > 0)) throw InputError("--max-jump", "must be > 0");
  r.plate = k.Get<std::string>("background", "");
  return r;
}

// A track's frames first..last as full-frame masks (empty frames all 0).
py::array_t<std::uint8_t> TrackMasks(const PersonTrack& t, cv::Size size) {
  ClipArray masks(static_cast<int>(t.frames.size()), size, 1);
  for (int i = t.first; i <= t.last(); ++i) masks.Set(i - t.first, t.FullMask(i, size));
  return masks.array();
}

py::dict TrackDict(const PersonTrack& t, cv::Size size) {
  const cv::Rect b = t.Box();
  const auto run = t.LongestCleanRun();
  py::list flaws;
  for (int i = t.first; i <= t.last(); ++i)
    if (!t.at(i).flaw.empty()) flaws.append(py::make_tuple(i, t.at(i).flaw));
  py::dict d;
  d["id"] = t.id, d["first"] = t.first, d["last"] = t.last();
  d["clean"] = t.clean(), d["clean_frames"] = t.clean_frames();
  d["longest_clean"] = py::make_tuple(run.first, run.second);
  d["box"] = py::make_tuple(b.x, b.y, b.width, b.height);
  d["flaws"] = flaws;
  d["masks"] = TrackMasks(t, size);
  return d;
}

py::list Silhouettes(const py::handle& video, bool all, py::kwargs given) {
  if (!IsPath(video)) throw InputError("video", "expected the path of a video or frame folder");
  const std::string input = PathText(video);
  Keywords k(given, "silhouettes");
  SilhouettesRequest r = SilhouettesOptions(k, all);
  const std::function<void(int, int)> progress = ProgressOf(k.Object("progress"));
  k.Finish();
  std::optional<ClipSource> clip;
  VideoTracks tracks;
  VideoPerson person;
  {
    py::gil_scoped_release release;
    clip.emplace(input, ThreadCount() > 1);
    if (clip->frames() < 2) throw InputError(input, "needs at least two frames");
    SilhouetteOptions& so = r.video.silhouettes;
    if (!r.plate.empty())
      so.background = ReadPlate(r.plate, "--background", so.method, clip->size());
    tracks = TrackVideo(*clip, r.video, progress);
    if (!all) person = ChoosePerson(*clip, tracks, r.track_id, r.seed);
  }
  py::list out;
  if (all) {
    for (const PersonTrack& t : tracks.tracks) out.append(TrackDict(t, tracks.size));
    return out;
  }
  py::dict d = TrackDict(tracks.tracks[person.track_id], tracks.size);
  d["chosen"] = person.why;
  d["first"] = person.first, d["last"] = person.last;
  d["masks"] = ArrayFromImages(&person.masks);
  d["frames"] = ArrayFromImages(&person.frames);
  out.append(d);
  return out;
}

}  // namespace

void BindSilhouettes(py::module_& m) {
  m.def("silhouettes", &Silhouettes, py::arg("video"), py::arg("all") = true);
}

}  // namespace cmotion::py_module
