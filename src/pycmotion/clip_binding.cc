// Clips in and out of memory: cmotion.synth (the figure generator, as
// `cmotion synth`), cmotion.read (a frame folder or a video, as the commands
// read them) and cmotion.write (frames to a folder or a video, as the
// commands write them).
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "arrays.h"
#include "bindings.h"
#include "cmotion/core/error.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/frame_output.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/puppet/sequence.h"
#include "options.h"

namespace cmotion::py_module {
namespace {

puppet::Background BackgroundByName(const std::string& background) {
  if (background == "textured") return puppet::Background::kTextured;
  if (background == "plain") return puppet::Background::kPlain;
  if (background == "transparent") return puppet::Background::kTransparent;
  throw InputError("--background",
                   "expected textured, plain or transparent, got '" + background + "'");
}

// The options of `cmotion synth`, with its defaults and its checks.
puppet::SequenceOptions SynthOptions(Keywords& k) {
  puppet::SequenceOptions options;
  options.motion = puppet::MotionByName(k.Get<std::string>("motion", "walk")).name;
  options.body = puppet::BodyPreset(k.Get<std::string>("body", "adult"));
  const std::string root_from = k.Get<std::string>("root_from", "");
  if (!root_from.empty()) options.root_from = puppet::BodyPreset(root_from);
  const int frames = k.Get("frames", 40);
  if (frames < 1 || frames > 100000) throw InputError("--frames", "must be 1..100000");
  options.frames = frames;
  options.render.size = ParseSize(k.Get<std::string>("size", "360x300"), "--size");
  options.render.background = BackgroundByName(k.Get<std::string>("background", "textured"));
  options.render.pattern = !k.Flag("no_pattern");
  const double period = k.Get("period", 24.0), speed = k.Get("speed", 1.0);
  const double stature = k.Get("stature", 0.0);
  if (!(period > 0)) throw InputError("--period", "must be > 0");
  if (!(std::abs(speed) < 1000)) throw InputError("--speed", "must be finite");
  if (!(stature >= 0 && stature < 8192)) throw InputError("--stature", "must be 0..8192");
  options.timing.period_frames = period;
  options.timing.speed = speed;
  options.timing.phase = k.Get("phase", 0.0);
  options.timing.travel = k.Get("travel", 1.0);
  options.adult_stature_px = stature;
  return options;
}

// {frames, masks, joints {name: N×2}, meta (meta.json's text)}.
py::dict Synth(py::kwargs given) {
  Keywords k(given, "synth");
  const puppet::SequenceOptions options = SynthOptions(k);
  const std::function<void(int, int)> progress = ProgressOf(k.Object("progress"));
  k.Finish();
  puppet::Sequence sequence;
  puppet::RenderedSequence rendered;
  std::string meta;
  {
    py::gil_scoped_release release;
    sequence = puppet::GenerateSequence(options);
    rendered = puppet::RenderSequence(options);
    meta = puppet::SequenceMeta(sequence, options).dump(1);
  }
  if (progress) progress(options.frames, options.frames);
  py::dict joints;
  const int n = options.frames;
  for (std::size_t j = 0; j < sequence.poses[0].joints.size(); ++j) {
    py::array_t<double> xy(std::vector<py::ssize_t>{n, 2});
    auto at = xy.mutable_unchecked<2>();
    for (int t = 0; t < n; ++t) {
      at(t, 0) = sequence.poses[t].joints[j].second.x();
      at(t, 1) = sequence.poses[t].joints[j].second.y();
    }
    joints[py::str(sequence.poses[0].joints[j].first)] = xy;
  }
  py::dict out;
  out["frames"] = ArrayFromImages(&rendered.images);
  out["masks"] = ArrayFromImages(&rendered.masks);
  out["joints"] = joints;
  out["meta"] = meta;
  return out;
}

// Writes `frames` (and `masks`, else every frame's alpha or all set) to a
// folder or a video file as the commands do; `run_json` (text) beside a
// folder's frames as run.json.
void Write(const std::string& output, const py::handle& frames, const py::handle& masks,
           const std::string& run_json, double fps, bool force, int threads) {
  if (!(fps > 0 && fps <= 240)) throw InputError("--fps", "must be in (0, 240]");
  const std::vector<cv::Mat> images = ImagesFromSequence(frames, "frames", false);
  std::vector<cv::Mat> alphas;
  if (!masks.is_none()) alphas = ImagesFromSequence(masks, "masks", true);
  if (!alphas.empty() && alphas.size() != images.size())
    throw InputError("masks", "expected one per frame");
  std::string run = run_json.empty() ? "{}" : run_json;
  run = nlohmann::json::parse(run).dump(1) + "\n";
  py::gil_scoped_release release;
  FrameOutput out(output, {}, force, fps, threads);
  for (std::size_t t = 0; t < images.size(); ++t) {
    cv::Mat mask = alphas.empty() ? cv::Mat() : alphas[t];
    if (mask.empty() && images[t].channels() == 4) cv::extractChannel(images[t], mask, 3);
    if (mask.empty()) mask = cv::Mat(images[t].size(), CV_8UC1, cv::Scalar(255));
    out.Write(static_cast<int>(t), images[t], mask);
  }
  out.Finish(run);
}

// {indices, frames, masks}: a folder's frame_NNNN images as they are stored
// (BGR, or BGRA) and their masks (mask_NNNN, else the frame's alpha; none
// when neither), or every frame of a video (BGR, no masks).
py::dict Read(const std::string& path) {
  std::vector<int> indices;
  std::vector<cv::Mat> frames, masks;
  {
    py::gil_scoped_release release;
    if (IsVideoPath(path)) {
      frames = ReadVideo(path);
      for (std::size_t k = 0; k < frames.size(); ++k) indices.push_back(static_cast<int>(k));
    } else {
      // Frames where every entry has its image, masks where every one has its mask.
      bool all_framed = true, all_masked = true;
      for (const FrameEntry& e : ListFrameFolder(path)) {
        indices.push_back(e.index);
        if (!e.image.empty()) frames.push_back(ReadImage(e.image));
        all_framed = all_framed && !e.image.empty();
        if (!e.mask.empty())
          masks.push_back(ReadMask(e.mask));
        else if (!e.image.empty() && frames.back().channels() == 4)
          masks.push_back(MaskFromImage(frames.back()));
        else
          all_masked = false;
      }
      if (!all_framed) frames.clear();
      if (!all_masked) masks.clear();
    }
  }
  py::dict out;
  out["indices"] = indices;
  out["frames"] = frames.empty() ? py::object(py::none()) : py::object(ArrayFromImages(&frames));
  out["masks"] = masks.empty() ? py::object(py::none()) : py::object(ArrayFromImages(&masks));
  return out;
}

}  // namespace

void BindSynth(py::module_& m) {
  m.def("synth", &Synth, "The figure generator (cmotion synth) in memory.");
  m.def("read", &Read, py::arg("path"), "A frame folder or a video as the commands read them.");
  m.def("write", &Write, py::arg("output"), py::arg("frames"), py::arg("masks") = py::none(),
        py::arg("run_json") = "", py::arg("fps") = 10.0, py::arg("force") = false,
        py::arg("threads") = 0, "Frames to a folder or a video file, as the commands write them.");
}

}  // namespace cmotion::py_module
