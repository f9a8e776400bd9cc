#include "cmotion/pipeline/repair/method.h"

#include "cmotion/core/error.h"

namespace cmotion {

std::vector<std::string> RepairMethodNames() {
  return {"paper", "hold", "linear", "flow", "xu2008", "ding2007"};
}

RepairMethod RepairMethodByName(const std::string& name) {
  if (name == "paper") return RepairMethod::kPaper;
  if (name == "hold") return RepairMethod::kHold;
  if (name == "linear") return RepairMethod::kLinear;
  if (name == "flow") return RepairMethod::kFlow;
  if (name == "xu2008") return RepairMethod::kXu2008;
  if (name == "ding2007") return RepairMethod::kDing2007;
  throw InputError("--method", "expected paper, hold, linear or flow, got '" + name + "'");
}

bool NeedsReference(RepairMethod method) {
  return method == RepairMethod::kPaper || method == RepairMethod::kXu2008 ||
         method == RepairMethod::kDing2007;
}

std::string RepairMethodName(RepairMethod method) {
  switch (method) {
    case RepairMethod::kPaper:
      return "paper";
    case RepairMethod::kHold:
      return "hold";
    case RepairMethod::kLinear:
      return "linear";
    case RepairMethod::kFlow:
      return "flow";
    case RepairMethod::kXu2008:
      return "xu2008";
    case RepairMethod::kDing2007:
      return "ding2007";
  }
  return "?";
}

}  // namespace cmotion
