#include "cmotion/exe/animate_flags.h"

#include <regex>
#include <stdexcept>

#include "cmotion/core/error.h"
#include "cmotion/exe/cli_util.h"

namespace cmotion {
namespace {

// The inputs, the output and the background.
void AddInputFlags(CLI::App& app, AnimateFlags* f) {
  app.add_option("--image", f->image, "the photo")->required();
  app.add_option("--mask", f->mask, "the person's mask in the photo");
  app.add_option("--bbox", f->bbox, "X,Y,W,H around the person (GrabCut finds the mask)");
  app.add_option(
      "--save-mask", f->save_mask,
      "also write the photo's mask (given, cut out of --bbox, or found) to this .png, to "
      "check it or correct it and give it back as --mask");
  app.add_option("--reference", f->reference,
                 "the reference motion: a folder of masks (and its frames, whose colours help "
                 "match them), or a video file or folder of frames whose person is extracted "
                 "and tracked first")
      ->required();
  AddReferenceFlags(app, &f->reference_flags);
  app.add_option("--output", f->output, "output folder, or a .mp4/.avi/.gif file")->required();
  app.add_option("--background", f->background,
                 "inpaint (the person's place filled from the rest of the photo), smooth "
                 "(cv::inpaint: faster, smears), transparent, original, or #RRGGBB")
      ->capture_default_str();
  app.add_option("--points", f->options.points, "contour points")->capture_default_str();
  app.add_option("--fps", f->fps, "frame rate of a video output")->capture_default_str();
}

// The trajectories, the synthesis and the mesh.
void AddSynthesisFlags(CLI::App& app, AnimateFlags* f) {
  app.add_flag("--manifold", f->manifold,
               "denoise the reference trajectories on the contour manifold (off: measured worse "
               "on clean and noisy masks)");
  app.add_option("--synthesis", f->synthesis,
                 "shape synthesis: displacement, lever (displacement with the photo's own limb "
                 "lengths about the root), or segments (eq. 11, per-segment similarity)")
      ->capture_default_str()
      ->check(CLI::IsMember(SynthesisNames()));
  app.add_option("--segment-window", f->options.synthesis.window,
                 "segments: reference samples each side fitted for a segment's similarity")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--anchor-weight", f->options.synthesis.anchor_weight,
                 "segments: pull of each point towards its displacement target")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--no-segment-scale", f->no_segment_scale, "segments: rotation only");
  app.add_option("--trajectories", f->chain,
                 "reference trajectories: anchored (re-aligned to frame 0 each frame), own "
                 "(chained samples) or tracked")
      ->capture_default_str()
      ->check(CLI::IsMember({"anchored", "own", "tracked"}));
  app.add_option("--trajectory-smoothing", f->options.trajectory_smoothing,
                 "frames over which the reference points' sliding along the contour is "
                 "smoothed (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--width-turn", f->options.synthesis.width_turn,
                 "lever: fraction of a limb's turn applied to the photo's own width across it")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--reference-colours", f->options.reference_colour_weight,
                 "weight of the reference frames' colours (frame_NNNN beside mask_NNNN) in "
                 "matching its frames to one another (0: masks alone)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_flag("--mesh-overlay", f->options.mesh_overlay, "draw the deformed mesh on the frames");
}

// The carving, the canvas and the perspective.
void AddCarvingFlags(CLI::App& app, AnimateFlags* f) {
  app.add_flag("--no-carve", f->no_carve,
               "keep the whole moved photo where the reference shows background inside it");
  app.add_flag("--no-fill-holes", f->no_fill_holes,
               "leave the holes the moved photo gets where the reference's silhouette is whole "
               "(by default they are filled from the person's colours around them)");
  app.add_option("--canvas", f->canvas,
                 "photo: the frames are the photo's size; fit: grown so that every frame holds "
                 "the whole person (the background mirrored out to the new edges)")
      ->capture_default_str();
  app.add_flag("--carve-absolute", f->carve_absolute,
               "carve wherever the reference shows background, even what its start frame already "
               "leaves out of the photo (by default that is carried along, so that frame 1 "
               "continues the photo)");
  app.add_option("--carve-width-gain", f->options.carve_width_gain,
                 "carving: how much of the photo's width difference to the reference widens or "
                 "narrows the gaps cut between its parts (0: the reference's gaps)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--perspective", f->perspective,
                 "the reference's drift in depth (a walker going away shrinks and rises in the "
                 "image): auto removes it when the height changes steadily by 8% or more and the "
                 "feet move with it, off keeps it")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "off"}));
  app.add_option("--perspective-min-change", f->options.perspective_options.min_change,
                 "auto: the least change of the reference's height over the frames that is "
                 "removed")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
}

// The start, the timing and the run.
void AddTimingFlags(CLI::App& app, AnimateFlags* f) {
  app.add_option("--start", f->start,
                 "reference frame the photo's pose matches (the motion plays from it): a "
                 "number, or auto (the frame most like the photo, eq. 16)")
      ->capture_default_str();
  app.add_flag("--force", f->force,
               std::string(kForceHelp) + "; and write an output estimated above 4 GB");
  app.add_option("--travel", f->options.travel,
                 "how much of the reference's travel the person follows (1: as the reference, "
                 "scaled by the height ratio; 0: in place; its up-and-down motion is kept)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--speed", f->options.speed,
                 "play the motion this many times as fast as the reference (0.5: half speed; the "
                 "frames between the reference's interpolated along its trajectories)")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 20.0));
  app.add_option("--frames", f->options.frames,
                 "output frames (0: as many as the reference gives from the start at --speed; "
                 "more: a cyclic motion played round again, any other holding its last "
                 "posture)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  app.add_flag("--no-loop", f->no_loop,
               "past the reference's end, extend the motion along its last step (neither "
               "looped nor held)");
  app.add_option("--threads", f->options.threads,
                 "threads reading the reference, making the frames and writing a folder's PNGs (0: "
                 "every core); the output is the same for any count")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  app.add_flag("--quiet,-q", f->quiet, "no progress bar");
}

// --start: a frame number, or auto (-1).
int StartFrame(const std::string& start) {
  if (start == "auto") return -1;
  try {
    std::size_t used = 0;
    const int frame = std::stoi(start, &used);
    if (used != start.size() || frame < 0) throw std::invalid_argument("");
    return frame;
  } catch (const std::exception&) {
    throw InputError("--start", "expected a frame number or auto, got '" + start + "'");
  }
}

// --background into `options`.
void SetBackground(const std::string& background, AnimateOptions* options) {
  static const std::regex kColour(R"(#([0-9a-fA-F]{2})([0-9a-fA-F]{2})([0-9a-fA-F]{2}))");
  std::smatch cm;
  if (background == "inpaint")
    options->background = BackgroundMode::kInpaint;
  else if (background == "smooth")
    options->background = BackgroundMode::kSmooth;
  else if (background == "transparent")
    options->background = BackgroundMode::kTransparent;
  else if (background == "original")
    options->background = BackgroundMode::kOriginal;
  else if (std::regex_match(background, cm, kColour)) {
    options->background = BackgroundMode::kColour;
    options->colour = cv::Scalar(std::stoi(cm[3], nullptr, 16), std::stoi(cm[2], nullptr, 16),
                                 std::stoi(cm[1], nullptr, 16));
  } else {
    throw InputError("--background", "expected inpaint, smooth, transparent, original or #RRGGBB");
  }
}

}  // namespace

void AddAnimateFlags(CLI::App& app, AnimateFlags* flags) {
  AddInputFlags(app, flags);
  AddSynthesisFlags(app, flags);
  AddCarvingFlags(app, flags);
  AddTimingFlags(app, flags);
}

AnimateOptions AnimateOptionsFromFlags(const AnimateFlags& f) {
  AnimateOptions options = f.options;
  options.use_manifold = f.manifold;
  options.loop = !f.no_loop;
  options.synthesis.method = SynthesisByName(f.synthesis);
  options.synthesis.scale = !f.no_segment_scale;
  options.carve = !f.no_carve;
  options.carve_fill_holes = !f.no_fill_holes;
  options.carve_from_start = !f.carve_absolute;
  if (f.canvas != "photo" && f.canvas != "fit")
    throw InputError("--canvas", "expected photo or fit, got '" + f.canvas + "'");
  options.canvas_fit = f.canvas == "fit";
  options.perspective = f.perspective == "auto";
  options.chain = f.chain == "anchored" ? ChainMode::kAnchored
                  : f.chain == "own"    ? ChainMode::kOwnSamples
                                        : ChainMode::kTracked;
  options.start = StartFrame(f.start);
  if (options.points < 8 || options.points > 5000) throw InputError("--points", "must be 8..5000");
  if (!(f.fps > 0 && f.fps <= 240)) throw InputError("--fps", "must be in (0, 240]");
  SetBackground(f.background, &options);
  return options;
}

}  // namespace cmotion
