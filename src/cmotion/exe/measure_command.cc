// cmotion measure: the measurements behind the numbers in docs/ and the
// issue notes, on the figure generator's ground truth.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cmotion/core/error.h"
#include "cmotion/eval/correspondence_study.h"
#include "cmotion/eval/manifold_study.h"
#include "cmotion/eval/synthesis_study.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/exe/part_table.h"
#include "cmotion/puppet/body.h"
#include "cmotion/puppet/motion.h"

namespace cmotion {
namespace {

// Every flag of `measure` (its own subcommands apart).
struct MeasureFlags {
  std::string what;
  CorrespondenceStudyOptions study;
  bool json = false;
  int frames = 24;
  double pca_tolerance = 1e-2;  // the truncated window map's
  int window = 3;               // the library default
  int spatial = 0;
  int robust = ContourManifoldOptions().robust_iterations;
  bool keep_limbs = false;
  std::string angles = "both", synthesis = "lever";
  bool use_manifold = false;
  double width_turn = ShapeSynthesisOptions().width_turn;
  double trajectory_smoothing = SynthesisStudyOptions().trajectory_smoothing;
  bool no_parts = false;
};

void AddManifoldFlags(CLI::App& app, MeasureFlags* f) {
  app.add_option("--window", f->window, "manifold: temporal radius w of the window feature")
      ->capture_default_str();
  app.add_option("--robust-iterations", f->robust,
                 "manifold: robust re-projection rounds (default model)")
      ->capture_default_str();
  app.add_option("--spatial", f->spatial, "manifold: spatial radius s of the window feature")
      ->capture_default_str();
  app.add_option("--pca-tolerance", f->pca_tolerance,
                 "manifold: PCA variance cut-off of the truncated window rows")
      ->capture_default_str();
}

void AddCommonFlags(CLI::App& app, MeasureFlags* f) {
  app.add_option(
         "what", f->what,
         "what to measure: correspondence, trajectories, manifold, synthesis (and, with flags of "
         "their own: repair, segmentation, photo, fill; cmotion measure repair --help)")
      ->required();
  app.add_option("--frames", f->frames, "frames per sequence (trajectories, manifold, synthesis)")
      ->capture_default_str();
  CorrespondenceStudyOptions& study = f->study;
  app.add_option("--points", study.contour.points, "contour points")->capture_default_str();
  app.add_option("--contour-smoothing", study.contour.smoothing_sigma,
                 "Gaussian smoothing of the pixel outline before resampling, pixels")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 50.0));
  app.add_option("--start-frames", study.start_frames,
                 "correspondence: the frames each pair starts at, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(0, 990));
  app.add_option("--jitter", study.boundary_jitter, "boundary jitter of the masks, ±pixels")
      ->capture_default_str();
}

// The final stage's and the refinement's knobs.
void AddCorrespondenceFlags(CLI::App& app, CorrespondenceOptions* c) {
  app.add_option("--stretch-penalty", c->stretch_penalty,
                 "final stage: penalty on a step's deviation from the even dense step")
      ->capture_default_str();
  app.add_option("--gap-open", c->gap_open,
                 "final stage: cost of skipping a stretch of the target (0: no gaps)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--gap-extend", c->gap_extend, "final stage: cost per skipped target sample")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--refine", c->refine_iterations,
                 "refinement rounds with the geometric term (pairs matched by masks alone)")
      ->capture_default_str();
  app.add_flag("--refine-with-colours", c->refine_with_appearance,
               "refinement rounds also for pairs matched with their colours");
}

void AddLimbSwapFlags(CLI::App& app, MeasureFlags* f) {
  app.add_flag("--no-swap-limbs", f->keep_limbs,
               "pairs with colours: no swapped alignment of crossed limbs");
  LimbSwapOptions& limbs = f->study.correspondence.limbs;
  app.add_option("--swap-margin", limbs.margin, "crossed limbs: margin per point moved")
      ->capture_default_str();
  app.add_option("--swap-context-weight", limbs.context_weight,
                 "crossed limbs: weight of the shape contexts")
      ->capture_default_str();
  app.add_option("--swap-skip-top", limbs.skip_top,
                 "crossed limbs: fraction of the outline's height, from the top, without splits")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--swap-candidates", limbs.candidates, "crossed limbs: splits realigned")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--swap-split-reach", limbs.split_reach,
                 "crossed limbs: points around a root of a where b's split is tried")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--swap-row-reach", limbs.row_reach,
                 "crossed limbs: points around a root of b's match where a's split is tried")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
}

void AddRefinementFlags(CLI::App& app, MeasureFlags* f) {
  CorrespondenceOptions& c = f->study.correspondence;
  app.add_option("--geometric-weight", c.geometric_weight,
                 "refinement: weight of the squared distance to the TPS warp, spacings")
      ->capture_default_str();
  app.add_option("--refine-lambda", c.refine_lambda, "refinement: TPS smoothing of the warp")
      ->capture_default_str();
  app.add_option("--refine-control-points", c.refine_control_points,
                 "refinement: TPS control points of the warp")
      ->capture_default_str()
      ->check(CLI::Range(3, 100000));
  app.add_option("--density", c.density, "final stage: dense positions per target sample")
      ->capture_default_str();
  app.add_flag("--interpolate-costs", c.interpolate_costs,
               "final stage: dense costs interpolated between samples");
  app.add_option("--turning-weight", c.turning_weight,
                 "final stage: weight of the local turning angles")
      ->capture_default_str();
  app.add_option("--appearance-weight", c.appearance_weight,
                 "weight of the colours inside the outline in the matching of two frames of "
                 "one sequence (0: masks alone)")
      ->capture_default_str();
  app.add_option("--appearance-smoothing", f->study.appearance_smoothing,
                 "samples over which the contour is smoothed where its colours are read")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--band", c.band, "alignment band, samples (0: whole contour)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  app.add_option("--smoothing", c.smoothing,
                 "final stage: Gaussian smoothing of the matched positions, samples")
      ->capture_default_str();
}

void AddSynthesisFlags(CLI::App& app, MeasureFlags* f) {
  app.add_flag("--manifold", f->use_manifold,
               "synthesis: the trajectories denoised on the contour manifold");
  app.add_option("--width-turn", f->width_turn, "synthesis: lever's width turn")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--trajectory-smoothing", f->trajectory_smoothing,
                 "synthesis: frames over which the reference points' sliding is smoothed")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--synthesis", f->synthesis, "synthesis: displacement, lever or segments")
      ->check(CLI::IsMember(SynthesisNames()))
      ->capture_default_str();
  app.add_flag("--no-parts", f->no_parts,
               "synthesis: no per-part table (it animates every case whole)");
}

void AddShapeContextFlags(CLI::App& app, MeasureFlags* f) {
  ShapeContextOptions& sc = f->study.correspondence.shape_context;
  app.add_option("--angles", f->angles, "shape-context angles from: image, tangent, both")
      ->check(CLI::IsMember({"image", "tangent", "both"}))
      ->capture_default_str();
  app.add_option("--r-inner", sc.r_inner, "shape-context innermost radius, mean pairwise distances")
      ->capture_default_str();
  app.add_option("--r-outer", sc.r_outer, "shape-context outermost radius, mean pairwise distances")
      ->capture_default_str();
  app.add_option("--radial-bins", sc.radial_bins, "shape-context radial bins")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--angular-bins", sc.angular_bins, "shape-context angular bins")
      ->capture_default_str()
      ->check(CLI::Range(1, 360));
  app.add_option("--tangent-span", sc.tangent_span, "tangent chord half-length, samples")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
}

// The developer's knobs apart from what a user sets.
void GroupDeveloperKnobs(CLI::App& app) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> groups = {
      {"Developer knobs: manifold",
       {"--window", "--robust-iterations", "--spatial", "--pca-tolerance"}},
      {"Developer knobs: correspondence",
       {"--contour-smoothing",
        "--stretch-penalty",
        "--gap-open",
        "--gap-extend",
        "--refine",
        "--refine-with-colours",
        "--no-swap-limbs",
        "--swap-margin",
        "--swap-context-weight",
        "--swap-skip-top",
        "--swap-candidates",
        "--swap-split-reach",
        "--swap-row-reach",
        "--geometric-weight",
        "--refine-lambda",
        "--refine-control-points",
        "--density",
        "--interpolate-costs",
        "--turning-weight",
        "--appearance-weight",
        "--appearance-smoothing",
        "--band",
        "--smoothing"}},
      {"Developer knobs: shape contexts",
       {"--angles", "--r-inner", "--r-outer", "--radial-bins", "--angular-bins", "--tangent-span"}},
      {"Developer knobs: synthesis",
       {"--manifold", "--width-turn", "--trajectory-smoothing", "--synthesis"}},
  };
  for (const auto& [group, names] : groups) {
    for (const std::string& name : names) app.get_option(name)->group(group);
  }
}

// The flags read into the study's options, and their ranges checked.
void ApplyAndCheck(MeasureFlags* f) {
  CorrespondenceStudyOptions& study = f->study;
  study.correspondence.swap_limbs = !f->keep_limbs;
  using Angles = ShapeContextOptions::Angles;
  study.correspondence.shape_context.angles = f->angles == "image"     ? Angles::kImage
                                              : f->angles == "tangent" ? Angles::kTangent
                                                                       : Angles::kBoth;
  const std::string& what = f->what;
  if (what != "correspondence" && what != "trajectories" && what != "manifold" &&
      what != "synthesis") {
    throw InputError("what", "unknown measurement '" + what +
                                 "' (known: correspondence, trajectories, manifold, synthesis, "
                                 "repair)");
  }
  if (f->frames < 2 || f->frames > 1000) throw InputError("--frames", "must be 2..1000");
  if (f->robust < 0 || f->robust > 1000) throw InputError("--robust-iterations", "must be 0..1000");
  if (study.contour.points < 8 || study.contour.points > 5000) {
    throw InputError("--points", "must be 8..5000");
  }
  if (study.correspondence.density < 1 || study.correspondence.density > 16) {
    throw InputError("--density", "must be 1..16");
  }
}

// The default model over all motions.
void PrintManifoldSummary(const std::vector<ManifoldStudyRow>& rows) {
  double clean_max = 0, clean_sq = 0, before_sq = 0, after_sq = 0, worst = 1;
  int count = 0;
  for (const auto& r : rows) {
    if (r.model != "default") continue;
    clean_max = std::max(clean_max, r.clean_rms);
    clean_sq += r.clean_rms * r.clean_rms;
    before_sq += r.noisy_rms * r.noisy_rms;
    after_sq += r.denoised_rms * r.denoised_rms;
    worst = std::min(worst, 1.0 - r.denoised_rms / r.noisy_rms);
    ++count;
  }
  if (count > 0) {
    std::printf(
        "default over %d motions: clean RMS %.3f (worst motion %.3f), error reduction "
        "%.1f%% (worst motion %.1f%%)\n",
        count, std::sqrt(clean_sq / count), clean_max, 100 * (1 - std::sqrt(after_sq / before_sq)),
        100 * worst);
  }
}

// The shapes' table: per case, then the means of the other bodies and of
// the adult itself.
void PrintSynthesisRows(const std::vector<SynthesisStudyRow>& rows) {
  double sum[5] = {0, 0, 0, 0, 0}, same[5] = {0, 0, 0, 0, 0};
  int count = 0, same_count = 0;
  for (const auto& r : rows) {
    std::printf("%-12s %-12s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", r.motion.c_str(),
                r.body.c_str(), r.estimated, r.worst, r.true_partners, r.true_paths, r.true_map,
                r.own_motion);
    double* acc = r.body == "adult" ? same : sum;
    acc[0] += r.estimated, acc[1] += r.true_partners, acc[2] += r.true_paths;
    acc[3] += r.true_map, acc[4] += r.own_motion;
    ++(r.body == "adult" ? same_count : count);
  }
  if (count > 0 && same_count > 0) {
    std::printf(
        "other bodies: estimated %.3f, true partners %.3f, true paths %.3f, true map %.3f, "
        "against their own motion %.3f; the adult itself: %.3f, %.3f, %.3f, %.3f\n",
        sum[0] / count, sum[1] / count, sum[2] / count, sum[3] / count, sum[4] / count,
        same[0] / same_count, same[1] / same_count, same[2] / same_count, same[3] / same_count);
  }
}

// The per-part table of the cases whose body is (`adult`) or is not the
// adult's.
void PrintSynthesisParts(const std::vector<SynthesisStudyRow>& rows, bool adult, int frames) {
  std::vector<PartTableRow> table = {
      {"animate", {}, true},           {"photo held still", {}, true},
      {"shape: estimated", {}, false}, {"shape: true-part", {}, false},
      {"shape: true-path", {}, false}, {"shape: true-map", {}, false}};
  int cases = 0;
  for (const SynthesisStudyRow& r : rows) {
    if ((r.body == "adult") != adult) continue;
    const SynthesisPartCounts& p = r.parts;
    const std::vector<PartCounts>* counts[6] = {&p.animate,       &p.held,       &p.estimated,
                                                &p.true_partners, &p.true_paths, &p.true_map};
    for (int k = 0; k < 6; ++k) AddPartCounts(*counts[k], &table[k].counts);
    ++cases;
  }
  if (cases == 0) return;
  std::printf("%s, %d cases, frames 1-%d:\n", adult ? "the adult itself" : "other bodies", cases,
              frames - 1);
  PrintPartTable(table);
}

int MeasureSynthesis(const MeasureFlags& f) {
  SynthesisStudyOptions so;
  so.points = f.study.contour.points;
  so.frames = f.frames;
  so.use_manifold = f.use_manifold;
  so.jitter = f.study.boundary_jitter;
  so.synthesis.method = SynthesisByName(f.synthesis);
  so.synthesis.width_turn = f.width_turn;
  so.reference_colour_weight = f.study.correspondence.appearance_weight;
  so.trajectory_smoothing = f.trajectory_smoothing;
  so.score_parts = !f.no_parts;
  const auto rows = RunSynthesisStudy(so);
  if (f.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : rows) {
      out.push_back({{"motion", r.motion},
                     {"body", r.body},
                     {"estimated", r.estimated},
                     {"worst", r.worst},
                     {"true_partners", r.true_partners},
                     {"true_paths", r.true_paths},
                     {"true_map", r.true_map},
                     {"own_motion", r.own_motion}});
      if (so.score_parts) {
        out.back()["parts"] = {{"animate", PartCountsJson(r.parts.animate)},
                               {"held", PartCountsJson(r.parts.held)},
                               {"estimated", PartCountsJson(r.parts.estimated)}};
      }
    }
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::printf(
      "shape synthesis (%s): IoU of the filled synthesized contour against the object "
      "body's true mask, frames 1-%d, n = %d; estimated = animate's trajectories and "
      "partners (reference colours %g, smoothing %g); then true partners; then the "
      "reference's true material trajectories; then the reference's points carried onto "
      "the object body by their material (the ideal transfer); own = estimated against "
      "the object body's own grounded motion (the rest: the adult's root motion scaled by "
      "the height ratio)\n",
      f.synthesis.c_str(), so.frames - 1, so.points, so.reference_colour_weight,
      so.trajectory_smoothing);
  std::printf("%-12s %-12s %9s %9s %9s %9s %9s %9s\n", "motion", "body", "estimated", "worst",
              "true-part", "true-path", "true-map", "own");
  PrintSynthesisRows(rows);
  if (!so.score_parts) return 0;
  std::printf(
      "\nanimate: each case animated whole (mesh, texture, carving) from reference frame 0; "
      "photo held still: frame 0 as every frame; shape: the filled S_t above (no colours)\n");
  PrintPartTableLegend(so.part_scores);
  PrintSynthesisParts(rows, false, so.frames);
  PrintSynthesisParts(rows, true, so.frames);
  return 0;
}

int MeasureManifold(const MeasureFlags& f) {
  ManifoldStudyOptions mo;
  mo.points = f.study.contour.points;
  mo.frames = f.frames;
  mo.jitter = f.study.boundary_jitter > 0 ? f.study.boundary_jitter : 2.0;
  mo.truncated_pca_tolerance = f.pca_tolerance;
  mo.manifold.temporal_radius = f.window;
  mo.manifold.spatial_radius = f.spatial;
  mo.manifold.robust_iterations = f.robust;
  const auto rows = RunManifoldStudy(mo);
  nlohmann::json out = nlohmann::json::array();
  if (!f.json) {
    std::printf(
        "contour manifold: back-projection RMS error (px) against the true trajectories, "
        "n = %d, %d frames;\nbefore/after: trajectories from masks with ±%.1f px jitter "
        "and %d damaged arms, against the clean truth\n",
        mo.points, mo.frames, mo.jitter, mo.damaged_frames);
    std::printf("%-12s %-8s %3s %9s %9s %9s %9s\n", "motion", "model", "k", "clean", "before",
                "after", "reduction");
  }
  for (const auto& r : rows) {
    const char* feature = r.model.c_str();
    const double reduction = 1.0 - r.denoised_rms / r.noisy_rms;
    if (f.json) {
      out.push_back({{"motion", r.motion},
                     {"feature", feature},
                     {"k", r.dims},
                     {"clean_rms", r.clean_rms},
                     {"before_rms", r.noisy_rms},
                     {"after_rms", r.denoised_rms},
                     {"reduction", reduction},
                     {"outliers", r.outliers}});
    } else {
      const std::string k = r.model == "default" ? "-" : std::to_string(r.dims);
      std::printf("%-12s %-8s %3s %9.3f %9.3f %9.3f %8.1f%%\n", r.motion.c_str(), feature,
                  k.c_str(), r.clean_rms, r.noisy_rms, r.denoised_rms, 100 * reduction);
    }
  }
  if (f.json) {
    std::cout << out.dump(1) << "\n";
    return 0;
  }
  PrintManifoldSummary(rows);
  return 0;
}

int MeasureTrajectories(const MeasureFlags& f) {
  const int frames = f.frames;
  nlohmann::json out = nlohmann::json::object();
  if (!f.json) {
    std::printf(
        "trajectory accuracy (chained from frame 0; within one sample spacing of the "
        "material's true position), n = %d, %d frames\n",
        f.study.contour.points, frames);
    std::printf("%-12s %-12s %7s %7s %7s %7s %7s\n", "motion", "chaining", "t=1", "t=5", "t=10",
                "t=last", "mean");
  }
  for (ChainMode chain : {ChainMode::kOwnSamples, ChainMode::kTracked, ChainMode::kAnchored}) {
    const char* mode = chain == ChainMode::kOwnSamples ? "own-samples"
                       : chain == ChainMode::kTracked  ? "tracked"
                                                       : "anchored";
    const auto rows = RunTrajectoryStudy(f.study, frames, chain);
    double total = 0;
    for (const auto& r : rows) {
      auto at = [&](int t) { return r.accuracy_at[std::min<int>(t, frames - 1)]; };
      if (f.json) {
        out[mode][r.motion] = {{"accuracy_at", r.accuracy_at}, {"mean", r.mean}};
      } else {
        std::printf("%-12s %-12s %7.3f %7.3f %7.3f %7.3f %7.3f\n", r.motion.c_str(), mode, at(1),
                    at(5), at(10), at(frames - 1), r.mean);
      }
      total += r.mean / rows.size();
    }
    if (f.json)
      out[mode]["ALL"] = total;
    else
      std::printf("%-12s %-12s %47.3f\n", "ALL", mode, total);
  }
  if (f.json) std::cout << out.dump(1) << "\n";
  return 0;
}

void PrintCorrespondenceJson(const std::vector<CorrespondenceStudyRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    out.push_back({{"motion", r.motion},
                   {"body", r.body},
                   {"pairs", PairKindName(r.kind)},
                   {"assignment", r.accuracy.assignment},
                   {"corrected", r.accuracy.corrected},
                   {"final", r.accuracy.final},
                   {"side_swapped", r.accuracy.swapped},
                   {"pair_count", r.accuracy.pairs},
                   {"points", r.accuracy.points},
                   {"junctions", r.accuracy.junctions},
                   {"hidden", r.accuracy.hidden}});
  }
  std::cout << out.dump(1) << "\n";
}

void PrintAccuracyRow(const std::string& motion, const char* kind, const StageAccuracy& a) {
  const int all = a.points + a.junctions + a.hidden;
  const double left_out = all > 0 ? static_cast<double>(a.junctions + a.hidden) / all : 0;
  std::printf("%-12s %-12s %6d %11.3f %10.3f %7.3f %7.3f %6d %8d %6d %8.3f %7.3f\n", motion.c_str(),
              kind, a.pairs, a.assignment, a.corrected, a.final, a.swapped, a.points, a.junctions,
              a.hidden, left_out, a.final * (1 - left_out));
}

int MeasureCorrespondence(const MeasureFlags& f) {
  const auto rows = RunCorrespondenceStudy(f.study);
  if (f.json) {
    PrintCorrespondenceJson(rows);
    return 0;
  }
  std::printf(
      "correspondence accuracy (match within one sample spacing of the truth), n = %d; "
      "(c) with the frames' colours on pairs of one sequence at weight %g (0: masks alone)\n",
      f.study.contour.points, f.study.correspondence.appearance_weight);
  std::printf(
      "left out: the share of points not scored (junctions, where two parts' surfaces meet, "
      "and hidden material); (c)all: (c) with those counted as misses\n");
  std::printf("%-12s %-12s %6s %11s %10s %7s %7s %6s %8s %6s %8s %7s\n", "motion/body", "pairs",
              "count", "(a)assign", "(b)corr", "(c)final", "swapped", "points", "junction",
              "hidden", "left out", "(c)all");
  const PairKind kinds[] = {PairKind::kConsecutive, PairKind::kFiveApart, PairKind::kCrossBody};
  // Per motion (every body), per body (every motion), then everything.
  for (const std::string& motion : puppet::MotionNames()) {
    for (PairKind k : kinds)
      PrintAccuracyRow(motion, PairKindName(k), TotalForKind(rows, k, motion));
  }
  for (const std::string& body : puppet::BodyPresetNames()) {
    for (PairKind k : kinds) {
      const StageAccuracy a = TotalForKind(rows, k, "", body);
      if (a.pairs > 0) PrintAccuracyRow(body, PairKindName(k), a);
    }
  }
  for (PairKind k : kinds) PrintAccuracyRow("ALL", PairKindName(k), TotalForKind(rows, k));
  return 0;
}

}  // namespace

int RunMeasure(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "repair") return RunMeasureRepair(argc - 1, argv + 1);
  if (argc >= 2 && std::string(argv[1]) == "photo") return RunMeasurePhoto(argc - 1, argv + 1);
  if (argc >= 2 && std::string(argv[1]) == "fill") return RunMeasureFill(argc - 1, argv + 1);
  if (argc >= 2 && std::string(argv[1]) == "segmentation")
    return RunMeasureSegmentation(argc - 1, argv + 1);
  CLI::App app("Measure cmotion against the figure generator's ground truth.", "cmotion measure");
  MeasureFlags f;
  AddManifoldFlags(app, &f);
  AddCommonFlags(app, &f);
  AddCorrespondenceFlags(app, &f.study.correspondence);
  AddLimbSwapFlags(app, &f);
  AddRefinementFlags(app, &f);
  AddSynthesisFlags(app, &f);
  AddShapeContextFlags(app, &f);
  app.add_flag("--json", f.json, "print JSON on stdout");
  GroupDeveloperKnobs(app);
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  ApplyAndCheck(&f);
  if (f.what == "synthesis") return MeasureSynthesis(f);
  if (f.what == "manifold") return MeasureManifold(f);
  if (f.what == "trajectories") return MeasureTrajectories(f);
  return MeasureCorrespondence(f);
}

}  // namespace cmotion
