#include "cmotion/core/error.h"

#include <utility>

#include "cmotion/core/check.h"

namespace cmotion {

InputError::InputError(std::string subject, std::string problem)
    : std::runtime_error(subject + ": " + problem),
      subject_(std::move(subject)),
      problem_(std::move(problem)) {}

namespace internal {

void ThrowCheckError(const char* file, int line, const std::string& what) {
  throw CheckError(std::string(file) + ":" + std::to_string(line) + ": " + what);
}

}  // namespace internal
}  // namespace cmotion
