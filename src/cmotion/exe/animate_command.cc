// cmotion animate: a photo of a person + a reference motion (a folder of
// masks) -> the person performing the motion.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <optional>
#include <regex>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/exe/reference_input.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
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

}  // namespace

int RunAnimate(int argc, char** argv) {
  CLI::App app(
      "Animate the person in a photo with someone else's motion. Frame 0 is the "
      "person as in the photo; frame t follows the reference from its frame 0 to t.",
      "cmotion animate");
  std::string image_path, mask_path, bbox, reference, output, background = "inpaint";
  AnimateOptions options;
  double fps = 10;
  bool quiet = false, force = false, use_manifold = false, no_segment_scale = false;
  app.add_option("--image", image_path, "the photo")->required();
  app.add_option("--mask", mask_path, "the person's mask in the photo");
  app.add_option("--bbox", bbox, "X,Y,W,H around the person (GrabCut finds the mask)");
  std::string save_mask;
  app.add_option(
      "--save-mask", save_mask,
      "also write the photo's mask (given, cut out of --bbox, or found) to this .png, to "
      "check it or correct it and give it back as --mask");
  app.add_option("--reference", reference,
                 "the reference motion: a folder of masks (and its frames, whose colours help "
                 "match them), or a video file or folder of frames whose person is extracted "
                 "and tracked first")
      ->required();
  ReferenceFlags ref_flags;
  AddReferenceFlags(app, &ref_flags);
  app.add_option("--output", output, "output folder, or a .mp4/.avi/.gif file")->required();
  app.add_option("--background", background,
                 "inpaint (the person's place filled from the rest of the photo), smooth "
                 "(cv::inpaint: faster, smears), transparent, original, or #RRGGBB")
      ->capture_default_str();
  app.add_option("--points", options.points, "contour points")->capture_default_str();
  app.add_option("--fps", fps, "frame rate of a video output")->capture_default_str();
  app.add_flag("--manifold", use_manifold,
               "denoise the reference trajectories on the contour manifold (off: measured worse "
               "on clean and noisy masks)");
  std::string synthesis = "lever";
  app.add_option("--synthesis", synthesis,
                 "shape synthesis: displacement, lever (displacement with the photo's own limb "
                 "lengths about the root), or segments (eq. 11, per-segment similarity)")
      ->capture_default_str()
      ->check(CLI::IsMember(SynthesisNames()));
  app.add_option("--segment-window", options.synthesis.window,
                 "segments: reference samples each side fitted for a segment's similarity")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--anchor-weight", options.synthesis.anchor_weight,
                 "segments: pull of each point towards its displacement target")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--no-segment-scale", no_segment_scale, "segments: rotation only");
  std::string chain = "anchored";
  app.add_option("--trajectories", chain,
                 "reference trajectories: anchored (re-aligned to frame 0 each frame), own "
                 "(chained samples) or tracked")
      ->capture_default_str()
      ->check(CLI::IsMember({"anchored", "own", "tracked"}));
  app.add_option("--trajectory-smoothing", options.trajectory_smoothing,
                 "frames over which the reference points' sliding along the contour is "
                 "smoothed (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--width-turn", options.synthesis.width_turn,
                 "lever: fraction of a limb's turn applied to the photo's own width across it")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--reference-colours", options.reference_colour_weight,
                 "weight of the reference frames' colours (frame_NNNN beside mask_NNNN) in "
                 "matching its frames to one another (0: masks alone)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_flag("--mesh-overlay", options.mesh_overlay, "draw the deformed mesh on the frames");
  bool no_carve = false;
  app.add_flag("--no-carve", no_carve,
               "keep the whole moved photo where the reference shows background inside it");
  bool no_fill_holes = false;
  app.add_flag("--no-fill-holes", no_fill_holes,
               "leave the holes the moved photo gets where the reference's silhouette is whole "
               "(by default they are filled from the person's colours around them)");
  std::string canvas = "photo";
  app.add_option("--canvas", canvas,
                 "photo: the frames are the photo's size; fit: grown so that every frame holds "
                 "the whole person (the background mirrored out to the new edges)")
      ->capture_default_str();
  bool carve_absolute = false;
  app.add_flag("--carve-absolute", carve_absolute,
               "carve wherever the reference shows background, even what its start frame already "
               "leaves out of the photo (by default that is carried along, so that frame 1 "
               "continues the photo)");
  app.add_option("--carve-width-gain", options.carve_width_gain,
                 "carving: how much of the photo's width difference to the reference widens or "
                 "narrows the gaps cut between its parts (0: the reference's gaps)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  std::string perspective = "auto";
  app.add_option("--perspective", perspective,
                 "the reference's drift in depth (a walker going away shrinks and rises in the "
                 "image): auto removes it when the height changes steadily by 8% or more and the "
                 "feet move with it, off keeps it")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "off"}));
  app.add_option("--perspective-min-change", options.perspective_options.min_change,
                 "auto: the least change of the reference's height over the frames that is "
                 "removed")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  std::string start_frame = "0";
  app.add_option("--start", start_frame,
                 "reference frame the photo's pose matches (the motion plays from it): a "
                 "number, or auto (the frame most like the photo, eq. 16)")
      ->capture_default_str();
  app.add_flag("--force", force, kForceHelp);
  app.add_option("--travel", options.travel,
                 "how much of the reference's travel the person follows (1: as the reference, "
                 "scaled by the height ratio; 0: in place; its up-and-down motion is kept)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--speed", options.speed,
                 "play the motion this many times as fast as the reference (0.5: half speed; the "
                 "frames between the reference's interpolated along its trajectories)")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 20.0));
  app.add_option("--frames", options.frames,
                 "output frames (0: as many as the reference gives from the start at --speed; "
                 "more: a cyclic motion played round again, any other holding its last "
                 "posture)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  bool no_loop = false;
  app.add_flag("--no-loop", no_loop,
               "past the reference's end, extend the motion along its last step (neither "
               "looped nor held)");
  app.add_option("--threads", options.threads,
                 "threads reading the reference, making the frames and writing a folder's PNGs (0: "
                 "every core); the output is the same for any count")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  app.add_flag("--quiet,-q", quiet, "no progress bar");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  options.use_manifold = use_manifold;
  options.loop = !no_loop;
  options.synthesis.method = SynthesisByName(synthesis);
  options.synthesis.scale = !no_segment_scale;
  options.carve = !no_carve;
  options.carve_fill_holes = !no_fill_holes;
  options.carve_from_start = !carve_absolute;
  if (canvas != "photo" && canvas != "fit")
    throw InputError("--canvas", "expected photo or fit, got '" + canvas + "'");
  options.canvas_fit = canvas == "fit";
  options.perspective = perspective == "auto";
  options.chain = chain == "anchored" ? ChainMode::kAnchored
                  : chain == "own"    ? ChainMode::kOwnSamples
                                      : ChainMode::kTracked;
  if (start_frame == "auto") {
    options.start = -1;
  } else {
    try {
      std::size_t used = 0;
      options.start = std::stoi(start_frame, &used);
      if (used != start_frame.size() || options.start < 0) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw InputError("--start", "expected a frame number or auto, got '" + start_frame + "'");
    }
  }
  if (options.points < 8 || options.points > 5000) throw InputError("--points", "must be 8..5000");
  if (!(fps > 0 && fps <= 240)) throw InputError("--fps", "must be in (0, 240]");
  static const std::regex kColour(R"(#([0-9a-fA-F]{2})([0-9a-fA-F]{2})([0-9a-fA-F]{2}))");
  std::smatch cm;
  if (background == "inpaint")
    options.background = BackgroundMode::kInpaint;
  else if (background == "smooth")
    options.background = BackgroundMode::kSmooth;
  else if (background == "transparent")
    options.background = BackgroundMode::kTransparent;
  else if (background == "original")
    options.background = BackgroundMode::kOriginal;
  else if (std::regex_match(background, cm, kColour)) {
    options.background = BackgroundMode::kColour;
    options.colour = cv::Scalar(std::stoi(cm[3], nullptr, 16), std::stoi(cm[2], nullptr, 16),
                                std::stoi(cm[1], nullptr, 16));
  } else {
    throw InputError("--background", "expected inpaint, smooth, transparent, original or #RRGGBB");
  }
  const bool video_out = IsVideoPath(output);
  const std::vector<std::filesystem::path> inputs = {image_path, mask_path, reference};
  if (video_out)
    CheckOutputFile(output, inputs, force);
  else
    CheckOutputFolder(output, inputs, force);
  if (!save_mask.empty()) {
    if (std::filesystem::path(save_mask).extension() != ".png")
      throw InputError("--save-mask", "must name a .png file");
    CheckOutputFile(save_mask, inputs, force);
  }

  const cv::Mat image = ReadImage(image_path);
  nlohmann::json person;
  const cv::Mat mask = PhotoMask(image, image_path, mask_path, bbox, &person, quiet);

  const ReferenceMotion ref = LoadReference(
      reference, ref_flags,
      options.reference_colour_weight > 0 ? ColourFrames::kLater : ColourFrames::kNone, quiet,
      options.threads);
  // The colour frames read as each is matched, not all held.
  const ReferenceImages ref_images = ref.Images();
  const double colours = ref_images.count == 0 ? 0.0 : options.reference_colour_weight;

  // The frames are written as they are made (AnimateTo), never all held.
  FrameOutput out(output, inputs, force, fps, options.threads);
  int written = 0;
  Progress bar("animate", static_cast<int>(ref.masks.size()), quiet);
  const auto start = std::chrono::steady_clock::now();
  const AnimateResult result = AnimateTo(
      image, mask, ref.masks, ref_images, options,
      [&](int t, const cv::Mat& frame, const cv::Mat& coverage) {
        out.Write(t, frame, coverage);
        ++written;
      },
      [&bar](int done, int total_frames) {
        bar.SetTotal(total_frames);
        bar.Update(done);
      });
  out.Flush();
  bar.Finish();
  // The photo's pose against the reference's (eq. 16): the same view and a
  // like pose measure about 0.25 on the figures, a jumping jack's photo
  // against a walk 0.44-0.47, a deep squat 0.71, real front-view photos
  // against a side-view walk 0.68-0.91.
  constexpr double kFarPose = 0.5, kBetterStart = 0.15;
  const bool pose_known = !result.start_distances.empty();
  const bool pose_far = pose_known && result.start_distances[result.nearest_frame] > kFarPose;
  const bool better_start = pose_known && !pose_far &&
                            result.start_distances[result.start] >
                                result.start_distances[result.nearest_frame] + kBetterStart;
  // The photo's outline matched to reference outline of another length
  // than the heights give (AnimateResult::outline_mismatch): 0 on every
  // figure case, 0.28-1 on the real cases whose frames tear or stretch.
  constexpr double kOutlineMismatch = 0.1;
  const bool outline_mismatch = result.outline_mismatch > kOutlineMismatch;
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The self-check: frames whose silhouette changes where the reference's
  // does not (pipeline/self_check.h).
  const std::vector<SelfCheckFinding> findings = FindProblems(result.checks);

  {
    const AnimateTimings& tm = result.timings;
    nlohmann::json run = {{"command", "animate"},
                          {"image", image_path},
                          {"mask", mask_path},
                          {"bbox", bbox},
                          {"person", person},
                          {"reference", reference},
                          {"reference_source", ref.info},
                          {"frames", written},
                          {"parameters",
                           {{"points", options.points},
                            {"background", background},
                            {"manifold", options.use_manifold},
                            {"supersample", options.supersample},
                            {"synthesis", synthesis},
                            {"segment_window", options.synthesis.window},
                            {"segment_scale", options.synthesis.scale},
                            {"anchor_weight", options.synthesis.anchor_weight},
                            {"carve", options.carve},
                            {"fill_holes", options.carve_fill_holes},
                            {"carve_from_start", options.carve_from_start},
                            {"carve_margin", options.carve_margin},
                            {"carve_width_gain", options.carve_width_gain},
                            {"perspective", perspective},
                            {"perspective_min_change", options.perspective_options.min_change},
                            {"mesh_overlay", options.mesh_overlay},
                            {"trajectories", chain},
                            {"trajectory_smoothing", options.trajectory_smoothing},
                            {"width_turn", options.synthesis.width_turn},
                            {"reference_colours", colours},
                            {"start", result.start},
                            {"speed", options.speed},
                            {"travel", options.travel},
                            {"frames", options.frames}}},
                          {"seconds",
                           {{"contours", tm.contours},
                            {"correspondence", tm.correspondence},
                            {"describe", tm.describe},
                            {"chaining", tm.chaining},
                            {"triangulation", tm.triangulation},
                            {"arap_factor", tm.arap_factor},
                            {"manifold", tm.manifold},
                            {"mesh", tm.mesh},
                            {"background_wait", tm.background},
                            {"frames", tm.frames},
                            {"frame_parts",
                             {{"synthesis", tm.synthesis},
                              {"arap_solve", tm.arap_solve},
                              {"texture", tm.texture},
                              {"carve", tm.carve},
                              {"check", tm.check},
                              {"composite", tm.composite},
                              {"sink", tm.sink}}},
                            {"total", total}}}};
    if (!result.start_distances.empty()) {
      run["start_distances"] = result.start_distances;
      run["pose_match"] = {{"start", result.start},
                           {"start_distance", result.start_distances[result.start]},
                           {"nearest_frame", result.nearest_frame},
                           {"nearest_distance", result.start_distances[result.nearest_frame]},
                           {"far", pose_far},
                           {"better_start", better_start}};
    }
    run["outline_match"] = {{"beyond_lever_limits", result.outline_mismatch},
                            {"mismatch", outline_mismatch}};
    run["leaves_picture_at"] = result.leaves_picture_at;
    run["canvas"] = {{"mode", canvas},
                     {"offset", {result.canvas_offset.x, result.canvas_offset.y}}};
    nlohmann::json checked = nlohmann::json::array(), found = nlohmann::json::array();
    const auto figures = [](const SilhouetteFigures& f) {
      return nlohmann::json{{"area", f.area},     {"components", f.components},
                            {"holes", f.holes},   {"top", f.top},
                            {"bottom", f.bottom}, {"at_border", f.at_border}};
    };
    for (const FrameCheck& c : result.checks) {
      checked.push_back({{"ours", figures(c.ours)}, {"reference", figures(c.reference)}});
    }
    for (const SelfCheckFinding& f : findings) {
      found.push_back(
          {{"frame", f.frame}, {"what", f.what}, {"ours", f.ours}, {"reference", f.reference}});
    }
    const SelfCheckLimits limits;
    run["self_check"] = {{"limits",
                          {{"area_change", limits.area_change},
                           {"area_slack", limits.area_slack},
                           {"ground", limits.ground}}},
                         {"findings", found},
                         {"frames", checked}};
    if (result.cycle.period > 0 || result.looped || result.held_from >= 0) {
      run["cycle"] = {{"period", result.cycle.period},
                      {"mismatch", result.cycle.mismatch},
                      {"looped", result.looped},
                      {"held_from", result.held_from}};
    }
    if (options.carve) run["carve_inner_margin"] = result.carve_inner_margin;
    if (options.perspective) {
      run["perspective"] = {{"applied", result.perspective.applied},
                            {"scale_change", result.perspective.TotalChange()},
                            {"fit", result.perspective.fit},
                            {"ground_drift", result.perspective.ground_drift}};
    }
    out.Finish(run.dump(1) + "\n");
  }
  if (!save_mask.empty()) WriteMarkedPng(save_mask, mask);
  if (result.leaves_picture_at >= 0) {
    // A warning, quiet or not: the frames are written, but the person is cut.
    std::cerr << "cmotion animate: warning: the person leaves the picture at frame "
              << result.leaves_picture_at
              << (options.travel != 0
                      ? " (--travel 0 keeps them in place, --canvas fit grows the picture)"
                      : " (moving up or down with the reference; --canvas fit grows the picture)")
              << "\n";
  }
  if (pose_far) {
    std::cerr << "cmotion animate: warning: the photo's pose is far from every reference frame "
                 "(eq. 16 distance "
              << std::fixed << std::setprecision(2) << result.start_distances[result.nearest_frame]
              << std::defaultfloat << " at best, frame " << result.nearest_frame
              << "; the same view and a like pose measure about 0.25): the motion may not fit "
                 "the person (a front view driven by a side view, a seated photo driven by a "
                 "walk)\n";
  } else if (better_start) {
    std::cerr << "cmotion animate: warning: the reference's frame " << result.start
              << " is far from the photo's pose (eq. 16 distance " << std::fixed
              << std::setprecision(2) << result.start_distances[result.start] << "), frame "
              << result.nearest_frame << " is nearer ("
              << result.start_distances[result.nearest_frame] << std::defaultfloat
              << "): --start auto starts there\n";
  }
  if (outline_mismatch) {
    std::cerr << "cmotion animate: warning: "
              << static_cast<int>(std::lround(100 * result.outline_mismatch))
              << "% of the photo's outline is matched to a stretch of the reference's outline "
                 "of another length than their heights give (under 0.7 or over 1.5 times): the "
                 "two differ in pose or view, or the reference's limbs merge; those parts will "
                 "stretch or tear (run.json's outline_match)\n";
  }
  if (!findings.empty()) {
    std::cerr << "cmotion animate: warning: self-check: "
              << SummarizeProblems(findings, static_cast<int>(result.checks.size()))
              << ", where the reference's silhouette does not do so"
              << (video_out ? "" : " (run.json's self_check has every frame's figures)") << "\n";
  }
  if (result.held_from >= 0) {
    const int played = static_cast<int>(ref.masks.size()) - result.start;
    std::cerr << "cmotion animate: warning: the reference is not cyclic (";
    if (result.cycle.period > 0) {
      std::cerr << "its best period, " << result.cycle.period << " frames, mismatches by "
                << std::fixed << std::setprecision(2) << result.cycle.mismatch << std::defaultfloat
                << " > " << options.cycle_tolerance;
    } else {
      std::cerr << "its postures never come back";
    }
    std::cerr << "): from frame " << result.held_from
              << " on the person holds its last posture (--speed " << std::setprecision(3)
              << (played - 1.0) / std::max(1, written - 1) << std::defaultfloat
              << " would stretch its " << played << " frames over them)\n";
  }
  if (!quiet) {
    std::cerr << "cmotion animate: " << written << " frames in " << total << " s -> " << output
              << "\n";
  }
  return 0;
}

}  // namespace cmotion
