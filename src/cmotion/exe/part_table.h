// The per-part table `measure synthesis` and `measure repair` print beside
// their own (eval/part_scores.h): one row per method, for each part group
// the share of its truth pixels not covered, covered in the wrong colours,
// and either.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cmotion/eval/part_scores.h"

namespace cmotion {

/// One row: a method's counts per part group (puppet::PartGroup order);
/// without `colours`, a shape without texture (its colour column "-").
struct PartTableRow {
  std::string label;
  std::vector<PartCounts> counts;
  bool colours = true;
};

/// Prints the two header lines and the rows on stdout.
void PrintPartTable(const std::vector<PartTableRow>& rows);

/// The rows' explanation, printed above the table: what is counted and how
/// a colour is judged.
void PrintPartTableLegend(const PartScoreOptions& options);

/// `counts` as JSON: {part: {truth, uncovered, miscoloured, wrong}}.
nlohmann::json PartCountsJson(const std::vector<PartCounts>& counts);

}  // namespace cmotion
