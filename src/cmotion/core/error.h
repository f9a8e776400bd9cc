// Expected failures: bad input from the user (a missing file, an empty mask,
// an unreadable video). The CLI prints them as one line and exits with 2.
#pragma once

#include <stdexcept>
#include <string>

namespace cmotion {

/// Bad input. `subject()` names the input (a path, a flag), `problem()` says
/// what is wrong with it; `what()` is "subject: problem".
class InputError : public std::runtime_error {
 public:
  InputError(std::string subject, std::string problem);

  const std::string& subject() const { return subject_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string subject_;
  std::string problem_;
};

/// Exit status for bad input, per the command-line contract.
inline constexpr int kExitBadInput = 2;

}  // namespace cmotion
