// cmotion measure segmentation: every background model on a video with
// truth (eval/segmentation_study.h): figure-generator people walking over a
// real background, F-measure and frames per second per method.
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cmotion/core/error.h"
#include "cmotion/eval/segmentation_study.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/pipeline/repair_clip.h"
#include "cmotion/puppet/puppet.h"

namespace cmotion {

int RunMeasureSegmentation(int argc, char** argv) {
  CLI::App app(
      "Figure-generator people walking (both ways, at several depths, with cast shadows, sensor "
      "noise and a slow change of light) over a background: the median of --background-video "
      "(people who cross it are not in it), else the generator's own scene; precision, recall, "
      "F-measure and frames per second (one thread) of every background model.",
      "cmotion measure segmentation");
  std::string background_video, save;
  std::vector<std::string> methods = BackgroundMethodNames();
  SegmentationVideoOptions vo;
  bool json = false;
  app.add_option("--background-video", background_video,
                 "a static-camera video whose median is the scene");
  app.add_option("--methods", methods, "background models, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::IsMember(BackgroundMethodNames()));
  app.add_option("--frames", vo.frames, "frames")
      ->capture_default_str()
      ->check(CLI::Range(2, 5000));
  app.add_option("--people", vo.people, "people walking")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  app.add_option("--noise", vo.noise_sigma, "sensor noise, grey levels (σ)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 50.0));
  app.add_option("--light-end", vo.light_end, "the light's gain at the last frame")
      ->capture_default_str()
      ->check(CLI::Range(0.3, 2.0));
  app.add_option("--save", save, "also write the video as a frame folder (frames and truth masks)");
  app.add_flag("--json", json, "one JSON row per method on stdout");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  if (!save.empty()) CheckOutputFolder(save, {background_video}, false);
  cv::Mat background;
  if (!background_video.empty()) {
    background = ClipMedian(ClipSource(background_video), 60);
  } else {
    puppet::RenderOptions ro;
    ro.size = cv::Size(768, 576);
    background = puppet::RenderBackground(ro);
  }
  const SegmentationVideo video = MakeSegmentationVideo(background, vo);
  if (!save.empty()) {
    OutputFolder out(save, {background_video});
    for (std::size_t k = 0; k < video.frames.size(); ++k) {
      WritePng(out / FrameName(static_cast<int>(k)), video.frames[k]);
      WritePng(out / MaskName(static_cast<int>(k)), video.truth[k]);
    }
    out.Commit();
  }
  std::vector<BackgroundMethod> which;
  for (const std::string& m : methods) which.push_back(BackgroundMethodByName(m));
  const std::vector<SegmentationScore> scores = MeasureSegmentation(video, which);
  if (json) {
    for (const SegmentationScore& s : scores) {
      std::cout << nlohmann::json{{"method", s.method},   {"precision", s.precision},
                                  {"recall", s.recall},   {"f_measure", s.f_measure},
                                  {"worst_f", s.worst_f}, {"fps", s.frames_per_second}}
                       .dump()
                << "\n";
    }
    return 0;
  }
  std::printf("%d frames %dx%d, %d people, noise %.1f, light 1 -> %.2f\n", vo.frames,
              background.cols, background.rows, vo.people, vo.noise_sigma, vo.light_end);
  std::printf("%-8s %9s %7s %9s %8s %8s\n", "method", "precision", "recall", "F-measure", "worst F",
              "frames/s");
  for (const SegmentationScore& s : scores) {
    std::printf("%-8s %9.4f %7.4f %9.4f %8.4f %8.1f\n", s.method.c_str(), s.precision, s.recall,
                s.f_measure, s.worst_f, s.frames_per_second);
  }
  return 0;
}

}  // namespace cmotion
