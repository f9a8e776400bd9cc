#include "cmotion/exe/part_table.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "cmotion/puppet/puppet.h"

namespace cmotion {

void PrintPartTableLegend(const PartScoreOptions& options) {
  std::printf(
      "per part of the truth (legs: upper and lower legs and feet; arms: upper and lower arms "
      "and hands; body: pelvis, torso, neck, head), pooled over the frames scored: the share of "
      "the part's truth pixels the output does not cover (uncov), covers in the wrong colours "
      "(colour: both frames blurred with a Gaussian of sigma %g px, the mean over B, G, R of "
      "|difference| above %g on 0-255), and either (wrong)\n",
      options.blur_sigma, options.colour_tolerance);
}

void PrintPartTable(const std::vector<PartTableRow>& rows) {
  std::printf("%-24s", "");
  for (int g = 0; g < puppet::kPartGroupCount; ++g) {
    std::printf(" %-20s",
                (std::string("------- ") + puppet::PartGroupName(g) + " -------").c_str());
  }
  std::printf("\n%-24s", "method");
  for (int g = 0; g < puppet::kPartGroupCount; ++g)
    std::printf(" %6s %6s %6s", "uncov", "colour", "wrong");
  std::printf("\n");
  for (const PartTableRow& row : rows) {
    std::printf("%-24s", row.label.c_str());
    for (const PartCounts& c : row.counts) {
      if (row.colours) {
        std::printf(" %6.3f %6.3f %6.3f", c.UncoveredShare(), c.MiscolouredShare(), c.WrongShare());
      } else {
        std::printf(" %6.3f %6s %6.3f", c.UncoveredShare(), "-", c.WrongShare());
      }
    }
    std::printf("\n");
  }
}

nlohmann::json PartCountsJson(const std::vector<PartCounts>& counts) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t g = 0; g < counts.size(); ++g) {
    const PartCounts& c = counts[g];
    out[puppet::PartGroupName(static_cast<int>(g))] = {{"truth", c.truth},
                                                       {"uncovered", c.uncovered},
                                                       {"miscoloured", c.miscoloured},
                                                       {"wrong", c.WrongShare()}};
  }
  return out;
}

}  // namespace cmotion
