// cmotion measure repair: every repair method on the figure generator's
// truth (eval/repair_study.h), per gap length and over all.
#include <cstdio>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cmotion/core/error.h"
#include "cmotion/eval/repair_study.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/exe/part_table.h"
#include "cmotion/exe/repair_flags.h"
#include "cmotion/puppet/body.h"
#include "cmotion/puppet/motion.h"

namespace cmotion {

namespace {

void AddStudyFlags(CLI::App& app, RepairStudyOptions* options) {
  app.add_option("--methods", options->methods, "methods, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::IsMember(RepairMethodNames()));
  app.add_option("--gaps", options->gaps, "gap lengths, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  app.add_option("--bodies", options->bodies, "object bodies, comma-separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::IsMember(puppet::BodyPresetNames()));
  app.add_option("--motions", options->motions, "motions, comma-separated (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(puppet::MotionNames()));
  app.add_option("--clip-frames", options->clip_frames, "frames of each clip")
      ->capture_default_str()
      ->check(CLI::Range(8, 1000));
  app.add_option("--reference-frames", options->reference_frames, "frames of the reference")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  app.add_option("--reference-speed", options->reference_speed,
                 "the reference's cycles per clip cycle")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10.0));
  app.add_option("--reference-phase", options->reference_phase,
                 "where in its cycle the reference starts")
      ->capture_default_str();
}

void PrintJson(const std::vector<RepairStudyRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const RepairStudyRow& r : rows) {
    out.push_back({{"method", r.method},
                   {"used", r.used},
                   {"motion", r.motion},
                   {"body", r.body},
                   {"gap", r.gap},
                   {"iou", r.iou},
                   {"worst", r.worst},
                   {"accuracy", r.accuracy},
                   {"texture", r.texture},
                   {"cost", r.cost},
                   {"seconds", r.seconds},
                   {"parts", PartCountsJson(r.parts)}});
  }
  std::cout << out.dump(1) << "\n";
}

// Means per method and gap length, and over all gaps (gap 0).
struct Sum {
  double iou = 0, worst = 1, accuracy = 0, texture = 0, seconds = 0;
  int n = 0, fallbacks = 0;
  std::vector<PartCounts> parts;
};
using Sums = std::map<std::pair<std::string, int>, Sum>;

Sums SumRows(const std::vector<RepairStudyRow>& rows) {
  Sums sums;
  for (const RepairStudyRow& r : rows) {
    for (int g : {r.gap, 0}) {
      Sum& s = sums[{r.method, g}];
      s.iou += r.iou, s.accuracy += r.accuracy, s.texture += r.texture, s.seconds += r.seconds;
      s.worst = std::min(s.worst, r.worst);
      s.fallbacks += r.used != r.method;
      ++s.n;
      AddPartCounts(r.parts, &s.parts);
    }
  }
  return sums;
}

void PrintTable(const RepairStudyOptions& options, Sums& sums) {
  std::printf("%-8s %5s %7s %7s %9s %8s %9s %9s\n", "method", "gap", "iou", "worst", "accuracy",
              "texture", "fallback", "s/gap");
  for (const std::string& method : options.methods) {
    for (int g : options.gaps) {
      const Sum& s = sums[{method, g}];
      std::printf("%-8s %5d %7.4f %7.4f %9.4f %8.2f %9d %9.3f\n", method.c_str(), g, s.iou / s.n,
                  s.worst, s.accuracy / s.n, s.texture / s.n, s.fallbacks, s.seconds / s.n);
    }
    const Sum& s = sums[{method, 0}];
    std::printf("%-8s %5s %7.4f %7.4f %9.4f %8.2f %9d %9.3f\n", method.c_str(), "all", s.iou / s.n,
                s.worst, s.accuracy / s.n, s.texture / s.n, s.fallbacks, s.seconds / s.n);
  }
}

// The per-part table: a row per method and gap length, and over all gaps.
void PrintParts(const RepairStudyOptions& options, Sums& sums) {
  std::printf(
      "\nper part, over the gaps' frames (hold: the frame before the gap held; linear: the "
      "ends' contours interpolated; flow: the ends' frames along optical flow; paper: "
      "synthesized by the reference)\n");
  PrintPartTableLegend(options.part_scores);
  std::vector<PartTableRow> table;
  for (const std::string& method : options.methods) {
    for (int g : options.gaps) {
      table.push_back({method + " " + std::to_string(g), sums[{method, g}].parts, true});
    }
    table.push_back({method + " all", sums[{method, 0}].parts, true});
  }
  PrintPartTable(table);
}

}  // namespace

int RunMeasureRepair(int argc, char** argv) {
  CLI::App app(
      "Repair gaps of 4, 8 and 16 frames cut from the middle of figure-generator clips (every "
      "motion, several bodies) with the adult as the reference at another speed and phase; mask "
      "IoU, worst frame, the paper's accuracy and texture error per method and gap length, and "
      "per part of the body.",
      "cmotion measure repair");
  RepairStudyOptions options;
  bool json = false;
  AddStudyFlags(app, &options);
  RepairFlags flags;
  AddRepairFlags(app, &options.repair, &flags);
  app.add_flag("--json", json, "one JSON row per case on stdout");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  ApplyRepairFlags(flags, &options.repair);
  for (int g : options.gaps) {
    if (g + 2 * (options.repair.context + 1) > options.clip_frames) {
      throw InputError("--gaps", "a gap of " + std::to_string(g) +
                                     " with its context does not fit "
                                     "a clip of " +
                                     std::to_string(options.clip_frames) + " frames");
    }
  }
  const std::vector<RepairStudyRow> rows = RunRepairStudy(options);
  if (json) {
    PrintJson(rows);
    return 0;
  }
  Sums sums = SumRows(rows);
  PrintTable(options, sums);
  PrintParts(options, sums);
  return 0;
}

}  // namespace cmotion
