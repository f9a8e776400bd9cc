// cmotion repair: a clip of a person with missing or damaged frames + a
// reference motion (a folder of masks) -> every frame of the clip, the
// missing ones filled.
#include <chrono>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/exe/reference_input.h"
#include "cmotion/exe/repair_flags.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/frame_output.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/pipeline/repair_clip.h"

namespace cmotion {

int RunRepair(int argc, char** argv) {
  CLI::App app(
      "Repair the missing or damaged frames of a person in a clip with a reference motion "
      "performed by someone else (the paper's motion repairing, eq. 16). The output holds every "
      "frame of the clip: the good ones as they were, the missing ones filled.",
      "cmotion repair");
  std::string video, masks, missing, reference, output, method = "paper";
  ClipRepairOptions options;
  double fps = 0;
  bool quiet = false, force = false;
  app.add_option("--video", video,
                 "the clip: a frame folder (frame_NNNN.png; a number absent from it is a missing "
                 "frame) or a video file")
      ->required();
  app.add_option("--masks", masks,
                 "folder of the person's masks (mask_NNNN.png); default: the clip folder's own, "
                 "else extracted against the clip's median background (static camera)");
  app.add_option("--missing", missing,
                 "frames to repair: A-B[,C-D...] (inclusive, 0-based; replaced even when a file "
                 "exists), or auto (absent, blank or near-black frames, and silhouettes missing "
                 "or abnormal against their neighbours)")
      ->required();
  app.add_option("--reference", reference,
                 "folder of the reference motion's masks (and its frames, whose colours help "
                 "match them), a video file or folder of frames whose person is extracted and "
                 "tracked first, or self: the person's own motion in the runs of good frames "
                 "either side of each gap")
      ->required();
  ReferenceFlags ref_flags;
  AddReferenceFlags(app, &ref_flags);
  std::string person;
  app.add_option("--person", person,
                 "X,Y: a point on the person to repair in frame --person-frame, for a clip of "
                 "several people without masks (everyone is tracked against the clip's median and "
                 "that person's track is repaired); default: each frame's largest foreground "
                 "region");
  app.add_option("--person-id", options.person_id,
                 "the person to repair by track id (the ids of `cmotion silhouettes --all "
                 "--method median` on the clip)");
  app.add_option("--person-frame", options.person_frame,
                 "the frame --person points into (default: the one before the first gap named, "
                 "else 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--output", output, "output folder, or a .mp4/.avi/.gif file")->required();
  app.add_option("--method", method,
                 "paper (eq. 16 span search, synthesis from both ends), hold, linear "
                 "(corresponded contours interpolated, same renderer), flow (frames "
                 "interpolated along DIS optical flow), xu2008 (reference templates "
                 "rearranged by shape distance) or ding2007 (postures interpolated in an "
                 "LLE embedding)")
      ->capture_default_str()
      ->check(CLI::IsMember(RepairMethodNames()));
  RepairFlags flags;
  AddRepairFlags(app, &options.repair, &flags);
  bool whole = false;
  app.add_flag("--replace-whole", whole,
               "replace a damaged frame (one present but named missing, or found so) whole; by "
               "default only the person and where its own silhouette lay are replaced, the frame "
               "kept as it is elsewhere");
  app.add_option("--fps", fps, "frame rate of a video output (0: the clip's, or 25)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 240.0));
  app.add_flag("--force", force,
               "replace an existing output folder even if it holds files cmotion did not write");
  app.add_option("--threads", options.repair.threads,
                 "threads describing the frames, reading the clip ahead, repairing gaps side by "
                 "side and writing a folder's PNGs (0: every core); the output is the same for "
                 "any count")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  app.add_flag("--quiet,-q", quiet, "no progress bar");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  ApplyRepairFlags(flags, &options.repair);
  if (!person.empty()) options.person_seed = ParsePoint(person, "--person");
  if (!person.empty() && options.person_id >= 0)
    throw InputError("--person", "give --person or --person-id, not both");
  if (options.person_frame >= 0 && person.empty())
    throw InputError("--person-frame", "goes with --person");
  options.keep_damaged_background = !whole;
  options.missing = missing;
  options.masks = masks;
  options.repair.method = RepairMethodByName(method);
  const bool self = reference == "self";
  if (self && (!ref_flags.range.empty() || !ref_flags.track.empty() || ref_flags.track_id >= 0))
    throw InputError("--reference", "self takes no --reference-range, --track or --track-id");
  const std::vector<std::filesystem::path> inputs = {video, masks,
                                                     self ? std::string() : reference};
  const bool video_out = IsVideoPath(output);
  if (video_out)
    CheckOutputFile(output, inputs);
  else
    CheckOutputFolder(output, inputs, force);

  const auto start = std::chrono::steady_clock::now();
  const ClipSource clip(video, ThreadCount(options.repair.threads) > 1);
  if (options.person_seed.x >= 0 &&
      !options.person_seed.inside(cv::Rect(cv::Point(), clip.size()))) {
    throw InputError("--person", "point is outside the " + std::to_string(clip.size().width) + "x" +
                                     std::to_string(clip.size().height) + " frames");
  }
  std::optional<RepairReference> ref_motion;
  nlohmann::json reference_info = {{"from", self ? "self" : "masks"}};
  if (!self) {
    const ReferenceMotion ref =
        LoadReference(reference, ref_flags, ColourFrames::kNow, quiet, options.repair.threads);
    reference_info = ref.info;
    ref_motion.emplace(ref.masks.FullAll(), ref.images, options.repair.points);
  }

  // A folder's PNGs encoded on every core beside the repair.
  FrameOutput out(output, inputs, force, fps > 0 ? fps : clip.fps(), options.repair.threads);
  Progress bar("repair", clip.frames(), quiet);
  const ClipRepairReport report = RepairClip(
      clip, ref_motion ? &*ref_motion : nullptr, options,
      [&](int index, const cv::Mat& frame, const cv::Mat& mask, bool) {
        out.Write(index, frame, mask);
      },
      [&bar](int done, int) { bar.Update(done); });
  out.Flush();
  bar.Finish();
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  nlohmann::json gaps = nlohmann::json::array();
  for (const GapResult& g : report.gaps) {
    nlohmann::json spans = nlohmann::json::array();
    for (const SpanChoice& s : g.spans) {
      spans.push_back({{"start", s.start}, {"end", s.end}, {"rate", s.rate}, {"cost", s.cost}});
    }
    gaps.push_back(
        {{"first", g.gap.first},
         {"last", g.gap.last},
         {"before", g.before},
         {"after", g.after},
         {"method", g.method},
         {"note", g.note},
         {"mirrored", g.mirrored},
         {"linear_mix", g.linear_mix},
         {"reference_frames",
          g.reference_frames.first < 0
              ? nlohmann::json()
              : nlohmann::json{g.reference_frames.first, g.reference_frames.second}},
         {"spans", spans},
         {"templates", g.templates},
         {"seconds", {{"search", g.search_seconds}, {"synthesis", g.synthesis_seconds}}}});
  }
  nlohmann::json found = nlohmann::json::array();
  for (const MissingFrame& f : report.missing) {
    found.push_back({{"index", f.index}, {"reason", f.reason}});
  }
  const nlohmann::json run = {
      {"command", "repair"},
      {"video", video},
      {"masks", masks},
      {"masks_from", report.masks_from},
      {"several_people_at", report.several_people_at},
      {"person", report.person_track < 0
                     ? nlohmann::json()
                     : nlohmann::json{{"track", report.person_track},
                                      {"why", report.person_why},
                                      {"frames", {report.person_first, report.person_last}},
                                      {"people", report.people}}},
      {"reference", reference},
      {"reference_source", reference_info},
      {"frames", report.frames},
      {"missing_asked", missing},
      {"missing", found},
      {"method", method},
      {"parameters",
       {{"points", options.repair.points},
        {"context", options.repair.context},
        {"blend", options.repair.blend},
        {"mirror", options.repair.allow_mirror},
        {"height_weight", options.repair.height_weight},
        {"rate_weight", options.repair.rate_weight},
        {"linear_mix", {options.repair.linear_mix_from, options.repair.linear_mix_to}},
        {"max_cost", options.repair.max_cost}}},
      {"gaps", gaps},
      {"seconds", {{"total", total}}}};
  out.Finish(run.dump(1) + "\n");
  if (!report.several_people_at.empty()) {
    std::string at;
    for (std::size_t k = 0; k < report.several_people_at.size() && k < 6; ++k)
      at += (k ? ", " : "") + std::to_string(report.several_people_at[k]);
    if (report.several_people_at.size() > 6) at += ", ...";
    std::cerr << "cmotion repair: warning: the clip shows more than one person beside the gaps "
                 "(frames "
              << at
              << "): each frame's largest is taken, which may not be the same person either side; "
                 "name the person with --person X,Y or --person-id N\n";
  }
  if (!quiet && report.person_track >= 0) {
    std::cerr << "cmotion repair: the person is track " << report.person_track << " ("
              << report.person_why << "), frames " << report.person_first << "-"
              << report.person_last << ", of " << report.people << " tracked\n";
  }
  if (!quiet) {
    std::cerr << "cmotion repair: " << report.missing.size() << " frames in " << report.gaps.size()
              << " gaps repaired, " << report.frames << " frames in " << total << " s -> " << output
              << "\n";
  }
  return 0;
}

}  // namespace cmotion
