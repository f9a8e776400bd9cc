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

namespace {

// synth's flags as given.
struct SynthFlags {
  std::string motion = "walk", body = "adult", root_from, size_text = "360x300";
  std::string background = "textured", output;
  int frames = 40;
  double speed = 1, phase = 0, period = 24, travel = 1, stature = 0, fps = 10;
  bool no_pattern = false, quiet = false, force = false;
};

void AddFlags(CLI::App& app, SynthFlags* f) {
  std::string motions, bodies;
  for (const auto& m : puppet::MotionNames()) motions += (motions.empty() ? "" : ", ") + m;
  for (const auto& b : puppet::BodyPresetNames()) bodies += (bodies.empty() ? "" : ", ") + b;
  app.add_option("--motion", f->motion, "motion: " + motions)->capture_default_str();
  app.add_option("--body", f->body, "body preset: " + bodies)->capture_default_str();
  app.add_option("--frames", f->frames, "number of frames")->capture_default_str();
  app.add_option("--size", f->size_text, "canvas WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--output", f->output, "output folder, or a .mp4/.avi/.gif file")->required();
  app.add_option("--root-from", f->root_from,
                 "translate by this body's root motion scaled by the height ratio "
                 "(the truth for animate)");
  app.add_option("--speed", f->speed, "cycles run this many times faster")->capture_default_str();
  app.add_option("--phase", f->phase, "cycle offset at frame 0, in cycles")->capture_default_str();
  app.add_option("--period", f->period, "frames per cycle at speed 1")->capture_default_str();
  app.add_option("--travel", f->travel, "scale of forward travel (0: in place)")
      ->capture_default_str();
  app.add_option("--stature", f->stature, "adult height in pixels (0: 0.66 x canvas height)")
      ->capture_default_str();
  app.add_option("--background", f->background, "textured, plain or transparent")
      ->capture_default_str();
  app.add_option("--fps", f->fps, "frame rate of a video output")->capture_default_str();
  app.add_flag("--no-pattern", f->no_pattern, "plain clothes (no stripes or checks)");
  app.add_flag("--force", f->force, kForceHelp);
  app.add_flag("--quiet,-q", f->quiet, "no progress bar");
}

puppet::Background BackgroundByName(const std::string& background) {
  if (background == "textured") return puppet::Background::kTextured;
  if (background == "plain") return puppet::Background::kPlain;
  if (background == "transparent") return puppet::Background::kTransparent;
  throw InputError("--background",
                   "expected textured, plain or transparent, got '" + background + "'");
}

// The flags checked and read into the generator's options.
puppet::SequenceOptions SequenceOptionsOf(const SynthFlags& f) {
  puppet::SequenceOptions options;
  options.motion = puppet::MotionByName(f.motion).name;
  options.body = puppet::BodyPreset(f.body);
  if (!f.root_from.empty()) options.root_from = puppet::BodyPreset(f.root_from);
  if (f.frames < 1 || f.frames > 100000) throw InputError("--frames", "must be 1..100000");
  options.frames = f.frames;
  options.render.size = ParseSize(f.size_text, "--size");
  options.render.background = BackgroundByName(f.background);
  options.render.pattern = !f.no_pattern;
  if (!(f.period > 0)) throw InputError("--period", "must be > 0");
  if (!(std::abs(f.speed) < 1000)) throw InputError("--speed", "must be finite");
  if (!(f.stature >= 0 && f.stature < 8192)) throw InputError("--stature", "must be 0..8192");
  if (!(f.fps > 0 && f.fps <= 240)) throw InputError("--fps", "must be in (0, 240]");
  options.timing.period_frames = f.period;
  options.timing.speed = f.speed;
  options.timing.phase = f.phase;
  options.timing.travel = f.travel;
  options.adult_stature_px = f.stature;
  return options;
}

void WriteVideo(const puppet::Sequence& sequence, const puppet::SequenceOptions& options,
                const SynthFlags& f) {
  VideoWriter writer(f.output, f.fps, {}, f.force);
  Progress progress("synth", f.frames, f.quiet);
  cv::Mat image;
  for (int t = 0; t < f.frames; ++t) {
    puppet::RenderPose(sequence.poses[t], options.render, &image, nullptr);
    writer.Write(image);
    progress.Update(t + 1);
  }
  writer.Finish();
  progress.Finish();
}

}  // namespace

int RunSynth(int argc, char** argv) {
  CLI::App app(
      "Render the procedural figure performing a motion, with ground truth "
      "(frame_NNNN.png, mask_NNNN.png, parts_NNNN.png, meta.json), or as a video.",
      "cmotion synth");
  SynthFlags f;
  AddFlags(app, &f);
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  const puppet::SequenceOptions options = SequenceOptionsOf(f);
  if (IsVideoPath(f.output))
    CheckOutputFile(f.output, {}, f.force);
  else
    CheckOutputFolder(f.output, {}, f.force);
  const puppet::Sequence sequence = puppet::GenerateSequence(options);
  if (IsVideoPath(f.output)) {
    WriteVideo(sequence, options, f);
  } else {
    puppet::WriteSequenceFolder(sequence, options, f.output, f.force);
  }
  if (!f.quiet) {
    std::cerr << "cmotion synth: wrote " << f.frames << " frames to " << f.output << "\n";
  }
  return 0;
}

}  // namespace cmotion
