// cmotion animate: a photo of a person + a reference motion (a folder of
// masks) -> the person performing the motion.
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/animate_flags.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/exe/reference_input.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_output.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/pipeline/animate.h"
#include "cmotion/segment/photo_person.h"

namespace cmotion {
namespace {

// The photo's person: --mask, else --bbox by GrabCut, else the image's
// alpha, else found by the detectors and cut out by GrabCut. `how` tells
// run.json which, and what was found.
cv::Mat PhotoMask(const cv::Mat& image, const std::string& image_path, const std::string& mask_path,
                  const std::string& bbox, nlohmann::json* how, bool quiet) {
  if (!mask_path.empty()) {
    cv::Mat mask = ReadPersonMask(mask_path);
    CheckSameSize(mask, image.size(), mask_path);
    *how = {{"from", "mask"}};
    return mask;
  }
  const cv::Mat bgr = AsBgr(image);
  if (!bbox.empty()) {
    static const std::regex kBox(R"((\d+),(\d+),(\d+),(\d+))");
    std::smatch m;
    if (!std::regex_match(bbox, m, kBox)) throw InputError("--bbox", "expected X,Y,W,H");
    const cv::Rect r(std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]));
    if (r.width < 8 || r.height < 8 || (r & cv::Rect(0, 0, image.cols, image.rows)) != r) {
      throw InputError("--bbox", "must lie inside the image and be at least 8x8");
    }
    const PersonCut cut = CutPerson(bgr, r);
    if (cut.mask.empty()) {
      throw InputError("--bbox", cut.problem +
                                     "; draw the box around the whole person with a margin of "
                                     "background, or give --mask");
    }
    *how = {{"from", "bbox"},
            {"box", {r.x, r.y, r.width, r.height}},
            {"grabcut_iterations", cut.iterations},
            {"box_share", cut.box_share}};
    return cut.mask;
  }
  if (image.channels() == 4) {
    *how = {{"from", "alpha"}};
    return MaskFromImage(image);
  }
  const std::vector<PersonDetection> people = DetectPeople(bgr);
  if (people.empty()) {
    throw InputError(image_path,
                     "nobody found (HOG people, full-body, upper-body and face detectors); give "
                     "--bbox X,Y,W,H around the person, or --mask");
  }
  // The largest person whose cut-out is plausible.
  std::string problems;
  for (const PersonDetection& p : people) {
    const PersonCut cut = CutPerson(bgr, p.box);
    if (cut.mask.empty()) {
      problems += (problems.empty() ? "" : "; ") + p.detector + ": " + cut.problem;
      continue;
    }
    nlohmann::json found = nlohmann::json::array();
    for (const PersonDetection& q : people) {
      found.push_back(
          {{"detector", q.detector}, {"box", {q.box.x, q.box.y, q.box.width, q.box.height}}});
    }
    *how = {{"from", "detected"},
            {"detector", p.detector},
            {"box", {p.box.x, p.box.y, p.box.width, p.box.height}},
            {"people_found", people.size()},
            {"found", found},
            {"grabcut_iterations", cut.iterations},
            {"box_share", cut.box_share}};
    if (!quiet) {
      std::cerr << "cmotion animate: the person found by " << p.detector << " at " << p.box.x << ","
                << p.box.y << "," << p.box.width << "," << p.box.height;
      if (people.size() > 1) std::cerr << " (the largest of " << people.size() << " found)";
      std::cerr << "; check it with --save-mask, or give --bbox or --mask\n";
    }
    return cut.mask;
  }
  throw InputError(image_path, "found " + std::to_string(people.size()) +
                                   " people but could not cut one out (" + problems +
                                   "); give --bbox X,Y,W,H around the person, or --mask");
}

// The outputs checked before anything is read: a video file or a folder
// (CheckOutputFolder's rules), and --save-mask's .png; none may be an input.
void CheckOutputs(const AnimateFlags& flags, const std::vector<std::filesystem::path>& inputs) {
  if (IsVideoPath(flags.output))
    CheckOutputFile(flags.output, inputs, flags.force);
  else
    CheckOutputFolder(flags.output, inputs, flags.force);
  if (flags.save_mask.empty()) return;
  if (std::filesystem::path(flags.save_mask).extension() != ".png")
    throw InputError("--save-mask", "must name a .png file");
  CheckOutputFile(flags.save_mask, inputs, flags.force);
}

// The output's bytes as estimated before the first frame, frames x size:
// a folder's frame and mask PNGs measure about 2.2 bytes a pixel on the
// figure's inpainted backgrounds (7.1 MB for make demo's 30 frames of
// 360 x 300), a GIF 0.42, an H.264 .mp4 0.023; taken as 2.5, 0.5 and 0.05,
// and an .avi's motion JPEG as 0.5.
double EstimatedBytes(const std::string& output, int frames, cv::Size size) {
  const std::string ext = std::filesystem::path(output).extension().string();
  const double per_pixel = !IsVideoPath(output) ? 2.5 : ext == ".mp4" ? 0.05 : 0.5;
  return per_pixel * frames * static_cast<double>(size.area());
}

// Before the first frame: an output estimated over a few GB is refused
// without --force (--frames 100000 of one held posture wrote 23 GB), and
// the warnings known then are printed.
void BeforeFrames(const AnimateFlags& flags, const AnimateReport& early) {
  constexpr double kMostBytes = 4e9;
  const cv::Size size = early.result.frame_size;
  const double bytes = EstimatedBytes(flags.output, early.frames, size);
  if (bytes > kMostBytes && !flags.force) {
    std::ostringstream problem;
    problem << "would take about " << std::fixed << std::setprecision(1) << bytes / 1e9 << " GB ("
            << early.frames << " frames of " << size.width << " x " << size.height
            << "); fewer --frames, or --force to write it";
    throw InputError(flags.output, problem.str());
  }
  for (const std::string& warning : early.WarningsBeforeFrames()) {
    std::cerr << "cmotion animate: warning: " << warning << "\n";
  }
}

}  // namespace

int RunAnimate(int argc, char** argv) {
  CLI::App app(
      "Animate the person in a photo with someone else's motion. Frame 0 is the "
      "person as in the photo; frame t follows the reference from its frame 0 to t.",
      "cmotion animate");
  AnimateFlags flags;
  AddAnimateFlags(app, &flags);
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  const AnimateOptions options = AnimateOptionsFromFlags(flags);
  const std::vector<std::filesystem::path> inputs = {flags.image, flags.mask, flags.reference};
  CheckOutputs(flags, inputs);

  const cv::Mat image = ReadImage(flags.image);
  nlohmann::json person;
  const cv::Mat mask = PhotoMask(image, flags.image, flags.mask, flags.bbox, &person, flags.quiet);
  const ReferenceMotion ref = LoadReference(
      flags.reference, flags.reference_flags,
      options.reference_colour_weight > 0 ? ColourFrames::kLater : ColourFrames::kNone, flags.quiet,
      options.threads);

  // The frames are written as they are made, never all held; the colour
  // frames read as each is matched.
  FrameOutput out(flags.output, inputs, flags.force, flags.fps, options.threads);
  Progress bar("animate", static_cast<int>(ref.masks.size()), flags.quiet);
  AnimateCallbacks callbacks;
  callbacks.sink = [&out](int t, const cv::Mat& frame, const cv::Mat& coverage) {
    out.Write(t, frame, coverage);
  };
  callbacks.before_frames = [&flags](const AnimateReport& early) { BeforeFrames(flags, early); };
  callbacks.progress = [&bar](int done, int total_frames) {
    bar.SetTotal(total_frames);
    bar.Update(done);
  };
  AnimateReport report =
      AnimateWithReport(image, mask, ref.masks, ref.Images(), options, callbacks);
  out.Flush();
  bar.Finish();

  report.image = flags.image;
  report.mask = flags.mask;
  report.bbox = flags.bbox;
  report.person = person;
  report.reference = flags.reference;
  report.reference_source = ref.info;
  report.to_video = IsVideoPath(flags.output);
  out.Finish(report.ToJson());
  if (!flags.save_mask.empty()) WriteMarkedPng(flags.save_mask, mask);
  for (const std::string& warning : report.Warnings()) {
    std::cerr << "cmotion animate: warning: " << warning << "\n";
  }
  if (!flags.quiet) {
    std::cerr << "cmotion animate: " << report.frames << " frames in " << report.seconds << " s -> "
              << flags.output << "\n";
  }
  return 0;
}

}  // namespace cmotion
