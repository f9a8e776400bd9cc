// cmotion eval: mask and texture metrics of a prediction folder against the
// truth.
#include <cstdio>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cmotion/core/error.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/pipeline/repair.h"

namespace cmotion {
namespace {

nlohmann::json ScoresJson(const MaskScores& s) {
  return {{"iou", s.iou},
          {"dice", s.dice},
          {"accuracy", s.accuracy},
          {"boundary_f", s.boundary_f},
          {"truth_area", s.truth_area},
          {"pred_area", s.pred_area}};
}

}  // namespace

int RunEval(int argc, char** argv) {
  CLI::App app(
      "Score predicted masks (and frames) against ground truth: IoU, Dice, the "
      "paper's accuracy, boundary F-score and texture error.",
      "cmotion eval");
  std::string pred, truth, overlay;
  bool json = false, force = false;
  double tolerance = 2;
  app.add_option("--pred", pred, "prediction frame folder")->required();
  app.add_option("--truth", truth, "ground-truth frame folder")->required();
  app.add_option("--overlay", overlay,
                 "write overlay_NNNN.png per frame (truth only black, prediction only "
                 "red, both blue)");
  app.add_option("--tolerance", tolerance, "boundary match tolerance in pixels")
      ->capture_default_str();
  std::string only_frames;
  app.add_option("--frames", only_frames,
                 "score only these frames: A-B[,C-D...] (inclusive, 0-based), e.g. 1-39 to "
                 "leave out an animation's frame 0 (the photo itself) or a repair's gaps alone");
  app.add_flag("--json", json, "print the scores as JSON on stdout");
  app.add_flag("--force", force,
               "replace an existing --overlay folder even if it holds files cmotion did not "
               "write");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  if (!(tolerance >= 0 && tolerance < 1000)) throw InputError("--tolerance", "must be >= 0");

  EvalOptions options;
  options.boundary_tolerance_px = tolerance;
  if (!overlay.empty()) options.overlay_dir = overlay;
  options.force_overlay = force;
  if (!only_frames.empty()) {
    std::vector<bool> wanted;
    for (const FrameSpan& f : ParseFrameRanges("--frames", only_frames, 1000000000)) {
      if (static_cast<int>(wanted.size()) <= f.last) wanted.resize(f.last + 1, false);
      for (int i = f.first; i <= f.last; ++i) wanted[i] = true;
    }
    options.only = [wanted](int i) { return i < static_cast<int>(wanted.size()) && wanted[i]; };
  }
  const FolderEvaluation result = EvaluateFolders(pred, truth, options);

  if (json) {
    nlohmann::json frames = nlohmann::json::array();
    for (const FrameEvaluation& f : result.frames) {
      nlohmann::json j = ScoresJson(f.scores);
      j["index"] = f.index;
      j["texture_error"] = f.texture_error ? nlohmann::json(*f.texture_error) : nlohmann::json();
      frames.push_back(j);
    }
    nlohmann::json mean = ScoresJson(result.mean);
    mean["texture_error"] =
        result.mean_texture_error ? nlohmann::json(*result.mean_texture_error) : nlohmann::json();
    std::cout << nlohmann::json{{"frames", frames},
                                {"mean", mean},
                                {"worst",
                                 {{"index", result.worst_index}, {"iou", result.worst_iou}}}}
                     .dump(1)
              << "\n";
    return 0;
  }
  std::printf("%6s %7s %7s %9s %10s %8s\n", "frame", "iou", "dice", "accuracy", "boundaryF",
              "texture");
  for (const FrameEvaluation& f : result.frames) {
    std::printf("%6d %7.4f %7.4f %9.4f %10.4f ", f.index, f.scores.iou, f.scores.dice,
                f.scores.accuracy, f.scores.boundary_f);
    if (f.texture_error)
      std::printf("%8.2f\n", *f.texture_error);
    else
      std::printf("%8s\n", "-");
  }
  std::printf("%6s %7.4f %7.4f %9.4f %10.4f ", "mean", result.mean.iou, result.mean.dice,
              result.mean.accuracy, result.mean.boundary_f);
  if (result.mean_texture_error)
    std::printf("%8.2f\n", *result.mean_texture_error);
  else
    std::printf("%8s\n", "-");
  std::printf("worst iou %.4f at frame %d\n", result.worst_iou, result.worst_index);
  return 0;
}

}  // namespace cmotion
