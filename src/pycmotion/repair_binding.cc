// cmotion.repair: `cmotion repair` on a clip given as a path or as arrays,
// its frames returned instead of written, its run.json as the report.
#include <chrono>
#include <optional>

#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "arrays.h"
#include "bindings.h"
#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/reference_input.h"
#include "cmotion/exe/repair_flags.h"
#include "cmotion/pipeline/repair_clip.h"
#include "flags.h"
#include "options.h"
#include "staged_clip.h"

namespace cmotion::py_module {
namespace {

// The flags of `cmotion repair` that are options here (the clip, masks,
// missing frames, method and reference are arguments of their own).
struct RepairRequest {
  ClipRepairOptions options;
  ReferenceFlags reference;
  RepairFlags repair;
  std::string person;
  bool whole = false;
};

void ParseRepairFlags(const py::dict& given, RepairRequest* r) {
  CLI::App app("", "cmotion repair");
  AddReferenceFlags(app, &r->reference);
  AddRepairFlags(app, &r->options.repair, &r->repair);
  app.add_option("--person", r->person);
  app.add_option("--person-id", r->options.person_id);
  app.add_option("--person-frame", r->options.person_frame)->check(CLI::NonNegativeNumber);
  app.add_flag("--replace-whole", r->whole);
  app.add_option("--threads", r->options.repair.threads)->check(CLI::Range(0, 256));
  ParseFlagWords(app, FlagWords(given, {"reference", "reference_masks", "reference_frames",
                                        "progress", "quiet"}));
  ApplyRepairFlags(r->repair, &r->options.repair);
  if (!r->person.empty()) r->options.person_seed = ParsePoint(r->person, "--person");
  if (!r->person.empty() && r->options.person_id >= 0)
    throw InputError("--person", "give --person or --person-id, not both");
  if (r->options.person_frame >= 0 && r->person.empty())
    throw InputError("--person-frame", "goes with --person");
  r->options.keep_damaged_background = !r->whole;
}

// run.json as `cmotion repair` writes it.
nlohmann::json RepairRunJson(const ClipRepairReport& report, const ClipRepairOptions& options,
                             const StagedClip& clip, const std::string& reference,
                             const nlohmann::json& reference_info, const std::string& method,
                             double total) {
  nlohmann::json gaps = nlohmann::json::array();
  for (const GapResult& g : report.gaps) {
    nlohmann::json spans = nlohmann::json::array();
    for (const SpanChoice& s : g.spans)
      spans.push_back({{"start", s.start}, {"end", s.end}, {"rate", s.rate}, {"cost", s.cost}});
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
  for (const MissingFrame& f : report.missing)
    found.push_back({{"index", f.index}, {"reason", f.reason}});
  const RepairOptions& o = options.repair;
  return {{"command", "repair"},
          {"video", clip.clip_name()},
          {"masks", clip.masks_name()},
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
          {"missing_asked", options.missing},
          {"missing", found},
          {"method", method},
          {"parameters",
           {{"points", o.points},
            {"context", o.context},
            {"blend", o.blend},
            {"mirror", o.allow_mirror},
            {"height_weight", o.height_weight},
            {"rate_weight", o.rate_weight},
            {"linear_mix", {o.linear_mix_from, o.linear_mix_to}},
            {"max_cost", o.max_cost}}},
          {"gaps", gaps},
          {"seconds", {{"total", total}}}};
}

py::dict Repair(const py::handle& frames, const py::handle& masks, const std::string& missing,
                const std::string& method, py::kwargs given) {
  RepairRequest r;
  ParseRepairFlags(given, &r);
  Keywords k(given, "repair");
  const py::object reference_path = k.Object("reference");
  const py::object reference_masks = k.Object("reference_masks");
  const py::object reference_frames = k.Object("reference_frames");
  const bool quiet = k.Get("quiet", true);
  const std::function<void(int, int)> progress = ProgressOf(k.Object("progress"));
  const std::string reference =
      reference_path.is_none() ? std::string("(arrays)") : std::string(py::str(reference_path));
  const bool self = reference == "self";
  if (self &&
      (!r.reference.range.empty() || !r.reference.track.empty() || r.reference.track_id >= 0))
    throw InputError("--reference", "self takes no --reference-range, --track or --track-id");
  r.options.missing = missing;
  r.options.repair.method = RepairMethodByName(method);
  std::vector<cv::Mat> ref_masks, ref_images;
  if (!reference_masks.is_none()) {
    ref_masks = ImagesFromSequence(reference_masks, "reference", true);
    if (!reference_frames.is_none())
      ref_images = ImagesFromSequence(reference_frames, "reference frames", false);
  }
  const StagedClip clip(frames, masks);
  r.options.masks = clip.masks();
  std::vector<cv::Mat> out_frames, out_masks;
  ClipRepairReport report;
  nlohmann::json reference_info = {{"from", self ? "self" : "masks"}};
  double total = 0;
  {
    py::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    const ClipSource source(clip.clip(), ThreadCount(r.options.repair.threads) > 1);
    if (r.options.person_seed.x >= 0 &&
        !r.options.person_seed.inside(cv::Rect(cv::Point(), source.size())))
      throw InputError("--person", "point is outside the " + std::to_string(source.size().width) +
                                       "x" + std::to_string(source.size().height) + " frames");
    std::optional<RepairReference> ref_motion;
    if (!self && ref_masks.empty()) {
      const ReferenceMotion ref = LoadReference(reference, r.reference, ColourFrames::kNow, quiet,
                                                r.options.repair.threads);
      reference_info = ref.info;
      ref_motion.emplace(ref.masks.FullAll(), ref.images, r.options.repair.points);
    } else if (!self) {
      ref_motion.emplace(std::move(ref_masks), std::move(ref_images), r.options.repair.points);
    }
    report = RepairClip(
        source, ref_motion ? &*ref_motion : nullptr, r.options,
        [&](int, const cv::Mat& frame, const cv::Mat& mask, bool) {
          out_frames.push_back(frame.clone());
          out_masks.push_back(mask.clone());
        },
        progress);
    total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  py::dict out;
  out["frames"] = ArrayFromImages(&out_frames);
  out["masks"] = ArrayFromImages(&out_masks);
  out["report"] =
      RepairRunJson(report, r.options, clip, reference, reference_info, method, total).dump(1);
  return out;
}

}  // namespace

void BindRepair(py::module_& m) {
  m.def("repair", &Repair, py::arg("frames"), py::arg("masks"), py::arg("missing"),
        py::arg("method"));
}

}  // namespace cmotion::py_module
