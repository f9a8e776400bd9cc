// run.json of an animation, as `cmotion animate` writes it
// (exe/animate_command.cc), from the request and AnimateResult.
#include "animate_request.h"

namespace cmotion::py_module {
namespace {

nlohmann::json Parameters(const AnimateRequest& r, const AnimateResult& result, double colours) {
  const AnimateOptions& o = r.options;
  return {{"points", o.points},
          {"background", r.background},
          {"manifold", o.use_manifold},
          {"supersample", o.supersample},
          {"synthesis", r.synthesis},
          {"segment_window", o.synthesis.window},
          {"segment_scale", o.synthesis.scale},
          {"anchor_weight", o.synthesis.anchor_weight},
          {"carve", o.carve},
          {"fill_holes", o.carve_fill_holes},
          {"carve_from_start", o.carve_from_start},
          {"carve_margin", o.carve_margin},
          {"carve_width_gain", o.carve_width_gain},
          {"perspective", r.perspective},
          {"perspective_min_change", o.perspective_options.min_change},
          {"mesh_overlay", o.mesh_overlay},
          {"trajectories", r.chain},
          {"trajectory_smoothing", o.trajectory_smoothing},
          {"width_turn", o.synthesis.width_turn},
          {"reference_colours", colours},
          {"start", result.start},
          {"speed", o.speed},
          {"travel", o.travel},
          {"frames", o.frames}};
}

nlohmann::json Seconds(const AnimateTimings& tm, double total) {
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
          {"total", total}};
}

// The photo's pose against the reference's (eq. 16), with the command's
// thresholds: far over 0.5, a better start 0.15 nearer.
void AddPoseMatch(const AnimateResult& result, nlohmann::json* run) {
  if (result.start_distances.empty()) return;
  constexpr double kFarPose = 0.5, kBetterStart = 0.15;
  const double nearest = result.start_distances[result.nearest_frame];
  const bool far = nearest > kFarPose;
  const bool better = !far && result.start_distances[result.start] > nearest + kBetterStart;
  (*run)["start_distances"] = result.start_distances;
  (*run)["pose_match"] = {{"start", result.start},
                          {"start_distance", result.start_distances[result.start]},
                          {"nearest_frame", result.nearest_frame},
                          {"nearest_distance", nearest},
                          {"far", far},
                          {"better_start", better}};
}

nlohmann::json SelfCheck(const AnimateResult& result) {
  nlohmann::json checked = nlohmann::json::array(), found = nlohmann::json::array();
  const auto figures = [](const SilhouetteFigures& f) {
    return nlohmann::json{{"area", f.area},     {"components", f.components},
                          {"holes", f.holes},   {"top", f.top},
                          {"bottom", f.bottom}, {"at_border", f.at_border}};
  };
  for (const FrameCheck& c : result.checks)
    checked.push_back({{"ours", figures(c.ours)}, {"reference", figures(c.reference)}});
  for (const SelfCheckFinding& f : FindProblems(result.checks))
    found.push_back(
        {{"frame", f.frame}, {"what", f.what}, {"ours", f.ours}, {"reference", f.reference}});
  const SelfCheckLimits limits;
  return {{"limits",
           {{"area_change", limits.area_change},
            {"area_slack", limits.area_slack},
            {"ground", limits.ground}}},
          {"findings", found},
          {"frames", checked}};
}

}  // namespace

nlohmann::json AnimateRunJson(const AnimateRequest& request, const AnimateResult& result,
                              const AnimateRunInputs& in) {
  const AnimateOptions& o = request.options;
  nlohmann::json run = {{"command", "animate"},
                        {"image", in.image},
                        {"mask", in.mask},
                        {"bbox", request.bbox},
                        {"person", in.person},
                        {"reference", in.reference},
                        {"reference_source", in.reference_source},
                        {"frames", in.written},
                        {"parameters", Parameters(request, result, in.colours)},
                        {"seconds", Seconds(result.timings, in.total_seconds)}};
  AddPoseMatch(result, &run);
  constexpr double kOutlineMismatch = 0.1;
  run["outline_match"] = {{"beyond_lever_limits", result.outline_mismatch},
                          {"mismatch", result.outline_mismatch > kOutlineMismatch}};
  run["leaves_picture_at"] = result.leaves_picture_at;
  run["canvas"] = {{"mode", request.canvas},
                   {"offset", {result.canvas_offset.x, result.canvas_offset.y}}};
  run["self_check"] = SelfCheck(result);
  if (result.cycle.period > 0 || result.looped || result.held_from >= 0)
    run["cycle"] = {{"period", result.cycle.period},
                    {"mismatch", result.cycle.mismatch},
                    {"looped", result.looped},
                    {"held_from", result.held_from}};
  if (o.carve) run["carve_inner_margin"] = result.carve_inner_margin;
  if (o.perspective)
    run["perspective"] = {{"applied", result.perspective.applied},
                          {"scale_change", result.perspective.TotalChange()},
                          {"fit", result.perspective.fit},
                          {"ground_drift", result.perspective.ground_drift}};
  return run;
}

}  // namespace cmotion::py_module
