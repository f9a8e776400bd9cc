// cmotion synth: the ground-truth figure generator on the command line.
#include <iostream>

#include <CLI/CLI.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/video_io.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {

int RunSynth(int argc, char** argv) {
  CLI::App app(
      "Render the procedural figure performing a motion, with ground truth "
      "(frame_NNNN.png, mask_NNNN.png, meta.json), or as a video.",
      "cmotion synth");
  std::string motion = "walk", body = "adult", root_from, size_text = "360x300";
  std::string background = "textured", output;
  int frames = 40;
  double speed = 1, phase = 0, period = 24, travel = 1, stature = 0, fps = 10;
  bool no_pattern = false, quiet = false, force = false;
  std::string motions, bodies;
  for (const auto& m : puppet::MotionNames()) motions += (motions.empty() ? "" : ", ") + m;
  for (const auto& b : puppet::BodyPresetNames()) bodies += (bodies.empty() ? "" : ", ") + b;
  app.add_option("--motion", motion, "motion: " + motions)->capture_default_str();
  app.add_option("--body", body, "body preset: " + bodies)->capture_default_str();
  app.add_option("--frames", frames, "number of frames")->capture_default_str();
  app.add_option("--size", size_text, "canvas WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--output", output, "output folder, or a .mp4/.avi/.gif file")->required();
  app.add_option("--root-from", root_from,
                 "translate by this body's root motion scaled by the height ratio "
                 "(the truth for animate)");
  app.add_option("--speed", speed, "cycles run this many times faster")->capture_default_str();
  app.add_option("--phase", phase, "cycle offset at frame 0, in cycles")->capture_default_str();
  app.add_option("--period", period, "frames per cycle at speed 1")->capture_default_str();
  app.add_option("--travel", travel, "scale of forward travel (0: in place)")
      ->capture_default_str();
  app.add_option("--stature", stature, "adult height in pixels (0: 0.66 x canvas height)")
      ->capture_default_str();
  app.add_option("--background", background, "textured, plain or transparent")
      ->capture_default_str();
  app.add_option("--fps", fps, "frame rate of a video output")->capture_default_str();
  app.add_flag("--no-pattern", no_pattern, "plain clothes (no stripes or checks)");
  app.add_flag("--force", force,
               "replace an existing output folder even if it holds files cmotion did not write");
  app.add_flag("--quiet,-q", quiet, "no progress bar");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;

  puppet::SequenceOptions options;
  options.motion = puppet::MotionByName(motion).name;
  options.body = puppet::BodyPreset(body);
  if (!root_from.empty()) options.root_from = puppet::BodyPreset(root_from);
  if (frames < 1 || frames > 100000) throw InputError("--frames", "must be 1..100000");
  options.frames = frames;
  options.render.size = ParseSize(size_text, "--size");
  if (background == "textured") {
    options.render.background = puppet::Background::kTextured;
  } else if (background == "plain") {
    options.render.background = puppet::Background::kPlain;
  } else if (background == "transparent") {
    options.render.background = puppet::Background::kTransparent;
  } else {
    throw InputError("--background",
                     "expected textured, plain or transparent, got '" + background + "'");
  }
  options.render.pattern = !no_pattern;
  if (!(period > 0)) throw InputError("--period", "must be > 0");
  if (!(std::abs(speed) < 1000)) throw InputError("--speed", "must be finite");
  if (!(stature >= 0 && stature < 8192)) throw InputError("--stature", "must be 0..8192");
  if (!(fps > 0 && fps <= 240)) throw InputError("--fps", "must be in (0, 240]");
  options.timing.period_frames = period;
  options.timing.speed = speed;
  options.timing.phase = phase;
  options.timing.travel = travel;
  options.adult_stature_px = stature;

  if (IsVideoPath(output))
    CheckOutputFile(output, {});
  else
    CheckOutputFolder(output, {}, force);
  const puppet::Sequence sequence = puppet::GenerateSequence(options);
  if (IsVideoPath(output)) {
    VideoWriter writer(output, fps);
    Progress progress("synth", frames, quiet);
    cv::Mat image;
    for (int t = 0; t < frames; ++t) {
      puppet::RenderPose(sequence.poses[t], options.render, &image, nullptr);
      writer.Write(image);
      progress.Update(t + 1);
    }
    writer.Finish();
    progress.Finish();
  } else {
    puppet::WriteSequenceFolder(sequence, options, output, force);
  }
  if (!quiet) std::cerr << "cmotion synth: wrote " << frames << " frames to " << output << "\n";
  return 0;
}

}  // namespace cmotion
