#include "cmotion/pipeline/animate/report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "cmotion/pipeline/animate.h"

namespace cmotion {
namespace {

// The photo's pose against the reference's (eq. 16): the same view and a
// like pose measure about 0.25 on the figures, a jumping jack's photo
// against a walk 0.44-0.47, a deep squat 0.71, real front-view photos
// against a side-view walk 0.68-0.91.
constexpr double kFarPose = 0.5, kBetterStart = 0.15;
// The photo's outline matched to reference outline of another length than
// the heights give (AnimateResult::outline_mismatch): 0 on every figure
// case, 0.28-1 on the real cases whose frames tear or stretch.
constexpr double kOutlineMismatch = 0.1;

std::string SynthesisName(Synthesis method) {
  switch (method) {
    case Synthesis::kDisplacement:
      return "displacement";
    case Synthesis::kLever:
      return "lever";
    case Synthesis::kSegments:
      return "segments";
  }
  return "lever";
}

nlohmann::json Parameters(const AnimateReport& report) {
  const AnimateOptions& o = report.options;
  return {{"points", o.points},
          {"background", BackgroundName(o)},
          {"manifold", o.use_manifold},
          {"supersample", o.supersample},
          {"synthesis", SynthesisName(o.synthesis.method)},
          {"segment_window", o.synthesis.window},
          {"segment_scale", o.synthesis.scale},
          {"anchor_weight", o.synthesis.anchor_weight},
          {"carve", o.carve},
          {"fill_holes", o.carve_fill_holes},
          {"carve_from_start", o.carve_from_start},
          {"carve_margin", o.carve_margin},
          {"carve_width_gain", o.carve_width_gain},
          {"perspective", o.perspective ? "auto" : "off"},
          {"perspective_min_change", o.perspective_options.min_change},
          {"mesh_overlay", o.mesh_overlay},
          {"trajectories", ChainName(o.chain)},
          {"trajectory_smoothing", o.trajectory_smoothing},
          {"width_turn", o.synthesis.width_turn},
          {"reference_colours", report.reference_colours},
          {"start", report.result.start},
          {"speed", o.speed},
          {"travel", o.travel},
          {"frames", o.frames}};
}

nlohmann::json Seconds(const AnimateReport& report) {
  const AnimateTimings& tm = report.result.timings;
  return {{"contours", tm.contours},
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
          {"total", report.seconds}};
}

nlohmann::json Figures(const SilhouetteFigures& f) {
  return nlohmann::json{{"area", f.area}, {"components", f.components}, {"holes", f.holes},
                        {"top", f.top},   {"bottom", f.bottom},         {"at_border", f.at_border}};
}

nlohmann::json SelfCheck(const AnimateResult& result) {
  nlohmann::json checked = nlohmann::json::array(), found = nlohmann::json::array();
  for (const FrameCheck& c : result.checks) {
    checked.push_back({{"ours", Figures(c.ours)}, {"reference", Figures(c.reference)}});
  }
  for (const SelfCheckFinding& f : FindProblems(result.checks)) {
    found.push_back(
        {{"frame", f.frame}, {"what", f.what}, {"ours", f.ours}, {"reference", f.reference}});
  }
  const SelfCheckLimits limits;
  return {{"limits",
           {{"area_change", limits.area_change},
            {"area_slack", limits.area_slack},
            {"ground", limits.ground}}},
          {"findings", found},
          {"frames", checked}};
}

// What the run found beside the frames (run.json's keys after
// "parameters" and "seconds").
void Findings(const AnimateReport& report, nlohmann::json* run) {
  const AnimateResult& r = report.result;
  if (!r.start_distances.empty()) {
    (*run)["start_distances"] = r.start_distances;
    (*run)["pose_match"] = {{"start", r.start},
                            {"start_distance", r.start_distances[r.start]},
                            {"nearest_frame", r.nearest_frame},
                            {"nearest_distance", r.start_distances[r.nearest_frame]},
                            {"far", report.PoseFar()},
                            {"better_start", report.BetterStart()}};
  }
  (*run)["outline_match"] = {{"beyond_lever_limits", r.outline_mismatch},
                             {"mismatch", report.OutlineMismatch()}};
  (*run)["leaves_picture_at"] = r.leaves_picture_at;
  (*run)["canvas"] = {{"mode", report.options.canvas_fit ? "fit" : "photo"},
                      {"offset", {r.canvas_offset.x, r.canvas_offset.y}}};
  (*run)["self_check"] = SelfCheck(r);
  if (r.cycle.period > 0 || r.looped || r.held_from >= 0) {
    (*run)["cycle"] = {{"period", r.cycle.period},
                       {"mismatch", r.cycle.mismatch},
                       {"looped", r.looped},
                       {"held_from", r.held_from}};
  }
  if (report.options.carve) (*run)["carve_inner_margin"] = r.carve_inner_margin;
  if (report.options.perspective) {
    (*run)["perspective"] = {{"applied", r.perspective.applied},
                             {"scale_change", r.perspective.TotalChange()},
                             {"fit", r.perspective.fit},
                             {"ground_drift", r.perspective.ground_drift}};
  }
}

std::string PoseWarning(const AnimateReport& report) {
  const AnimateResult& r = report.result;
  std::ostringstream s;
  if (report.PoseFar()) {
    s << "the photo's pose is far from every reference frame (eq. 16 distance " << std::fixed
      << std::setprecision(2) << r.start_distances[r.nearest_frame] << std::defaultfloat
      << " at best, frame " << r.nearest_frame
      << "; the same view and a like pose measure about 0.25): the motion may not fit the "
         "person (a front view driven by a side view, a seated photo driven by a walk)";
  } else if (report.BetterStart()) {
    s << "the reference's frame " << r.start << " is far from the photo's pose (eq. 16 distance "
      << std::fixed << std::setprecision(2) << r.start_distances[r.start] << "), frame "
      << r.nearest_frame << " is nearer (" << r.start_distances[r.nearest_frame]
      << std::defaultfloat << "): --start auto starts there";
  }
  return s.str();
}

std::string HeldWarning(const AnimateReport& report) {
  const AnimateResult& r = report.result;
  const int played = report.reference_frames - r.start;
  std::ostringstream s;
  s << "the reference is not cyclic (";
  if (r.cycle.period > 0) {
    s << "its best period, " << r.cycle.period << " frames, mismatches by " << std::fixed
      << std::setprecision(2) << r.cycle.mismatch << std::defaultfloat << " > "
      << report.options.cycle_tolerance;
  } else {
    s << "its postures never come back";
  }
  s << "): from frame " << r.held_from << " on the person holds its last posture (--speed "
    << std::setprecision(3) << (played - 1.0) / std::max(1, report.frames - 1) << std::defaultfloat
    << " would stretch its " << played << " frames over them)";
  return s.str();
}

}  // namespace

std::string BackgroundName(const AnimateOptions& options) {
  switch (options.background) {
    case BackgroundMode::kInpaint:
      return "inpaint";
    case BackgroundMode::kSmooth:
      return "smooth";
    case BackgroundMode::kTransparent:
      return "transparent";
    case BackgroundMode::kOriginal:
      return "original";
    case BackgroundMode::kColour:
      break;
  }
  char name[8];
  std::snprintf(name, sizeof name, "#%02X%02X%02X", static_cast<int>(options.colour[2]),
                static_cast<int>(options.colour[1]), static_cast<int>(options.colour[0]));
  return name;
}

std::string ChainName(ChainMode mode) {
  switch (mode) {
    case ChainMode::kAnchored:
      return "anchored";
    case ChainMode::kOwnSamples:
      return "own";
    case ChainMode::kTracked:
      return "tracked";
  }
  return "anchored";
}

bool AnimateReport::PoseFar() const {
  return !result.start_distances.empty() && result.start_distances[result.nearest_frame] > kFarPose;
}

bool AnimateReport::BetterStart() const {
  return !result.start_distances.empty() && !PoseFar() &&
         result.start_distances[result.start] >
             result.start_distances[result.nearest_frame] + kBetterStart;
}

bool AnimateReport::OutlineMismatch() const { return result.outline_mismatch > kOutlineMismatch; }

std::string AnimateReport::ToJson() const {
  nlohmann::json run = {{"command", "animate"},
                        {"image", image},
                        {"mask", mask},
                        {"bbox", bbox},
                        {"person", person},
                        {"reference", reference},
                        {"reference_source", reference_source},
                        {"frames", frames},
                        {"parameters", Parameters(*this)},
                        {"seconds", Seconds(*this)}};
  Findings(*this, &run);
  return run.dump(1) + "\n";
}

std::vector<std::string> AnimateReport::Warnings() const {
  std::vector<std::string> warnings;
  if (result.leaves_picture_at >= 0) {
    warnings.push_back(
        "the person leaves the picture at frame " + std::to_string(result.leaves_picture_at) +
        (options.travel != 0
             ? " (--travel 0 keeps them in place, --canvas fit grows the picture)"
             : " (moving up or down with the reference; --canvas fit grows the picture)"));
  }
  if (PoseFar() || BetterStart()) warnings.push_back(PoseWarning(*this));
  if (OutlineMismatch()) {
    warnings.push_back(
        std::to_string(static_cast<int>(std::lround(100 * result.outline_mismatch))) +
        "% of the photo's outline is matched to a stretch of the reference's outline of "
        "another length than their heights give (under 0.7 or over 1.5 times): the two differ "
        "in pose or view, or the reference's limbs merge; those parts will stretch or tear "
        "(run.json's outline_match)");
  }
  const std::vector<SelfCheckFinding> findings = FindProblems(result.checks);
  if (!findings.empty()) {
    warnings.push_back(
        "self-check: " + SummarizeProblems(findings, static_cast<int>(result.checks.size())) +
        ", where the reference's silhouette does not do so" +
        (to_video ? "" : " (run.json's self_check has every frame's figures)"));
  }
  return warnings;
}

std::vector<std::string> AnimateReport::WarningsBeforeFrames() const {
  if (result.held_from < 0) return {};
  return {HeldWarning(*this)};
}

AnimateReport AnimateWithReport(const cv::Mat& photo, const cv::Mat& photo_mask,
                                const CroppedMasks& reference,
                                const ReferenceImages& reference_images,
                                const AnimateOptions& options, const AnimateCallbacks& callbacks) {
  AnimateReport report;
  report.options = options;
  report.reference_frames = reference.size();
  report.reference_colours = reference_images.count == 0 ? 0.0 : options.reference_colour_weight;
  const auto t0 = std::chrono::steady_clock::now();
  const auto before_frames = [&](const AnimateResult& known) {
    if (!callbacks.before_frames) return;
    AnimateReport early = report;
    early.result = known;
    early.frames = known.frame_count;
    callbacks.before_frames(early);
  };
  report.result = AnimateTo(
      photo, photo_mask, reference, reference_images, options,
      [&](int t, const cv::Mat& frame, const cv::Mat& mask) {
        callbacks.sink(t, frame, mask);
        ++report.frames;
      },
      callbacks.progress, before_frames);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace cmotion
