// cmotion silhouettes: one person's masks from a static-camera video (or a
// folder of frames): a background model, the foreground of every frame, and
// the person under --track followed through it.
#include <iostream>
#include <regex>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/segment/silhouettes.h"

namespace cmotion {

int RunSilhouettes(int argc, char** argv) {
  CLI::App app(
      "Extract one person's silhouettes from a static-camera video or frame folder. "
      "Writes mask_NNNN.png (and frame_NNNN.png) from frame --from on, numbered from 0.",
      "cmotion silhouettes");
  std::string input, output, method = "median", track;
  int first = 0, last = -1;
  bool quiet = false, force = false;
  SilhouetteOptions so;
  TrackOptions to;
  app.add_option("--input", input, "video file or folder of frames")->required();
  app.add_option("--output", output, "output folder")->required();
  app.add_option("--method", method, "background model: median, mog2 or knn")
      ->capture_default_str()
      ->check(CLI::IsMember({"median", "mog2", "knn"}));
  app.add_option("--track", track, "X,Y: a point on the person in frame --from")->required();
  app.add_option("--from", first, "first frame")->capture_default_str();
  app.add_option("--to", last, "last frame, inclusive (-1: the end)")->capture_default_str();
  app.add_option("--threshold", so.threshold,
                 "median: foreground difference, 0-255 (0: from the frame's noise)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 255.0));
  app.add_option("--min-area", to.min_area, "smallest person, pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  app.add_option("--max-jump", to.max_jump, "largest move between frames, pixels")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--force", force,
               "replace an existing output folder even if it holds files cmotion did not write");
  app.add_flag("--quiet,-q", quiet, "no progress bar");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  static const std::regex kPoint(R"((\d+),(\d+))");
  std::smatch m;
  if (!std::regex_match(track, m, kPoint)) throw InputError("--track", "expected X,Y");
  to.seed = cv::Point(std::stoi(m[1]), std::stoi(m[2]));
  if (first < 0) throw InputError("--from", "must be >= 0");
  to.first = first;
  to.last = last;
  so.method = method == "median" ? BackgroundMethod::kMedian
              : method == "mog2" ? BackgroundMethod::kMog2
                                 : BackgroundMethod::kKnn;
  CheckOutputFolder(output, {input}, force);

  std::vector<cv::Mat> frames;
  if (IsVideoPath(input)) {
    frames = ReadVideo(input);
  } else {
    for (const FrameEntry& e : ListFrameFolder(input)) {
      if (e.image.empty()) continue;
      cv::Mat f = ReadImage(e.image);
      if (f.channels() == 4) cv::cvtColor(f, f, cv::COLOR_BGRA2BGR);
      if (f.channels() == 1) cv::cvtColor(f, f, cv::COLOR_GRAY2BGR);
      if (!frames.empty()) CheckSameSize(f, frames[0].size(), e.image.string());
      frames.push_back(f);
    }
  }
  if (frames.size() < 2) throw InputError(input, "needs at least two frames");
  if (!to.seed.inside(cv::Rect(0, 0, frames[0].cols, frames[0].rows))) {
    throw InputError("--track", "point is outside the " + std::to_string(frames[0].cols) + "x" +
                                    std::to_string(frames[0].rows) + " frames");
  }
  const std::vector<cv::Mat> foreground = ForegroundMasks(frames, so);
  const Track person = TrackPerson(foreground, to);

  OutputFolder out(output, {input}, force);
  Progress bar("silhouettes", static_cast<int>(person.masks.size()), quiet);
  nlohmann::json areas = nlohmann::json::array();
  for (std::size_t k = 0; k < person.masks.size(); ++k) {
    WritePng(out / MaskName(static_cast<int>(k)), person.masks[k]);
    WritePng(out / FrameName(static_cast<int>(k)), frames[person.first + k]);
    areas.push_back(cv::countNonZero(person.masks[k]));
    bar.Update(static_cast<int>(k + 1));
  }
  bar.Finish();
  const nlohmann::json run = {{"command", "silhouettes"},  {"input", input},
                              {"method", method},          {"track", {to.seed.x, to.seed.y}},
                              {"first", person.first},     {"frames", person.masks.size()},
                              {"lost_at", person.lost_at}, {"areas", areas}};
  const std::string text = run.dump(1) + "\n";
  WriteFileAtomically(out / "run.json", text.data(), text.size());
  out.Commit();
  if (!quiet) {
    std::cerr << "cmotion silhouettes: " << person.masks.size() << " frames from frame "
              << person.first << " -> " << output;
    if (person.lost_at >= 0) std::cerr << " (person lost at frame " << person.lost_at << ")";
    std::cerr << "\n";
  }
  return 0;
}

}  // namespace cmotion
