#include "cmotion/pipeline/repair/report.h"

#include <nlohmann/json.hpp>

#include "cmotion/pipeline/repair/method.h"

namespace cmotion {
namespace {

nlohmann::json GapJson(const GapResult& g) {
  nlohmann::json spans = nlohmann::json::array();
  for (const SpanChoice& s : g.spans) {
    spans.push_back({{"start", s.start}, {"end", s.end}, {"rate", s.rate}, {"cost", s.cost}});
  }
  return {{"first", g.gap.first},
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
          {"seconds", {{"search", g.search_seconds}, {"synthesis", g.synthesis_seconds}}}};
}

nlohmann::json ParametersJson(const RepairOptions& o) {
  return {{"points", o.points},
          {"context", o.context},
          {"blend", o.blend},
          {"mirror", o.allow_mirror},
          {"height_weight", o.height_weight},
          {"rate_weight", o.rate_weight},
          {"linear_mix", {o.linear_mix_from, o.linear_mix_to}},
          {"max_cost", o.max_cost}};
}

}  // namespace

nlohmann::json RepairReport::ToJson() const {
  nlohmann::json gap_list = nlohmann::json::array();
  for (const GapResult& g : gaps) gap_list.push_back(GapJson(g));
  nlohmann::json found = nlohmann::json::array();
  for (const MissingFrame& f : missing) found.push_back({{"index", f.index}, {"reason", f.reason}});
  return {{"command", "repair"},
          {"video", video},
          {"masks", masks},
          {"masks_from", masks_from},
          {"several_people_at", several_people_at},
          {"person", person_track < 0 ? nlohmann::json()
                                      : nlohmann::json{{"track", person_track},
                                                       {"why", person_why},
                                                       {"frames", {person_first, person_last}},
                                                       {"people", people}}},
          {"reference", reference},
          {"reference_source", nlohmann::json::parse(reference_source)},
          {"frames", frames},
          {"missing_asked", missing_asked},
          {"missing", found},
          {"method", RepairMethodName(repair.method)},
          {"parameters", ParametersJson(repair)},
          {"gaps", gap_list},
          {"seconds", {{"total", seconds}}}};
}

}  // namespace cmotion
