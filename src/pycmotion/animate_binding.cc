// cmotion.animate and cmotion.animate_frames: `cmotion animate` on a photo
// and a reference given as arrays or paths, the frames returned (all at
// once, or one at a time from a FrameStream) and run.json as the report.
#include <chrono>
#include <memory>

#include <pybind11/stl.h>

#include "animate_request.h"
#include "arrays.h"
#include "bindings.h"
#include "cmotion/core/error.h"
#include "cmotion/io/cropped_masks.h"
#include "frame_stream.h"
#include "inputs.h"
#include "options.h"

namespace cmotion::py_module {
namespace {

// Everything a run needs, taken from Python while the GIL is held.
struct AnimateJob {
  cv::Mat image, mask;
  AnimateRequest request;
  AnimateRunInputs inputs;
  std::vector<cv::Mat> reference_masks, reference_images;  // when given as arrays
  bool quiet = true;
  std::function<void(int, int)> progress;
};

std::shared_ptr<AnimateJob> PrepareAnimate(const py::handle& image, const py::handle& mask,
                                           const py::dict& given) {
  auto job = std::make_shared<AnimateJob>();
  job->request = ParseAnimateFlags(
      given, {"reference", "reference_masks", "reference_frames", "progress", "quiet"});
  Keywords k(given, "animate");
  const py::object path = k.Object("reference");
  const py::object masks = k.Object("reference_masks"), frames = k.Object("reference_frames");
  job->quiet = k.Get("quiet", true);
  job->progress = ProgressOf(k.Object("progress"));
  job->image = ImageArg(image, "image");
  job->inputs.image = IsPath(image) ? PathText(image) : "(array)";
  if (!mask.is_none()) {
    job->mask = MaskArg(mask, "mask");
    job->inputs.mask = IsPath(mask) ? PathText(mask) : "(array)";
  }
  if (!path.is_none()) {
    job->inputs.reference = PathText(path);
  } else if (!masks.is_none()) {
    job->inputs.reference = "(arrays)";
    job->reference_masks = ImagesFromSequence(masks, "reference", true);
    if (!frames.is_none())
      job->reference_images = ImagesFromSequence(frames, "reference frames", false);
    if (job->reference_masks.size() < 2) throw InputError("reference", "needs at least two masks");
    if (!job->reference_images.empty() &&
        job->reference_images.size() != job->reference_masks.size())
      throw InputError("reference frames", "expected one per mask");
    if (!job->request.reference.range.empty() || !job->request.reference.track.empty() ||
        job->request.reference.track_id >= 0)
      throw InputError("--reference-range", "applies to a reference video or a folder of frames");
  } else {
    throw InputError("--reference", "is required");
  }
  return job;
}

// The run itself, without the GIL: the photo's person, the reference, the
// frames to `sink`; returns run.json's text.
std::string RunAnimateJob(AnimateJob& job, const FrameSink& sink) {
  AnimateOptions& options = job.request.options;
  const cv::Mat mask =
      PhotoPersonMask(job.image, job.inputs.image, job.mask, job.request.bbox, &job.inputs.person);
  ReferenceMotion ref;
  if (job.reference_masks.empty()) {
    ref = LoadReference(
        job.inputs.reference, job.request.reference,
        options.reference_colour_weight > 0 ? ColourFrames::kLater : ColourFrames::kNone, job.quiet,
        options.threads);
  } else {
    ref.masks = CroppedMasks(job.reference_masks);
    job.reference_masks.clear();
    if (options.reference_colour_weight > 0) ref.images = std::move(job.reference_images);
    ref.info = {{"from", "masks"}};
  }
  const ReferenceImages ref_images = ref.Images();
  job.inputs.reference_source = ref.info;
  job.inputs.colours = ref_images.count == 0 ? 0.0 : options.reference_colour_weight;
  job.inputs.reference_frames = static_cast<int>(ref.masks.size());
  const auto start = std::chrono::steady_clock::now();
  int written = 0;
  const AnimateResult result = AnimateTo(
      job.image, mask, ref.masks, ref_images, options,
      [&](int t, const cv::Mat& frame, const cv::Mat& coverage) {
        sink(t, frame, coverage);
        ++written;
      },
      job.progress);
  job.inputs.written = written;
  job.inputs.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return AnimateRunJson(job.request, result, job.inputs).dump(1);
}

py::dict Animate(const py::handle& image, const py::handle& mask, py::kwargs given) {
  const std::shared_ptr<AnimateJob> job = PrepareAnimate(image, mask, given);
  std::vector<cv::Mat> frames, masks;
  std::string report;
  {
    py::gil_scoped_release release;
    report = RunAnimateJob(*job, [&](int, const cv::Mat& frame, const cv::Mat& coverage) {
      frames.push_back(frame.clone());
      masks.push_back(coverage.clone());
    });
  }
  py::dict out;
  out["frames"] = ArrayFromImages(&frames);
  out["masks"] = ArrayFromImages(&masks);
  out["report"] = report;
  return out;
}

std::unique_ptr<FrameStream> AnimateFrames(const py::handle& image, const py::handle& mask,
                                           py::kwargs given) {
  const std::shared_ptr<AnimateJob> job = PrepareAnimate(image, mask, given);
  return std::make_unique<FrameStream>(
      [job](const FrameStream::Sink& sink) { return RunAnimateJob(*job, sink); });
}

}  // namespace

void BindAnimate(py::module_& m) {
  BindFrameStream(m);
  m.def("animate", &Animate, py::arg("image"), py::arg("mask") = py::none());
  m.def("animate_frames", &AnimateFrames, py::arg("image"), py::arg("mask") = py::none());
}

}  // namespace cmotion::py_module
