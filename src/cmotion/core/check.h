// Checks of broken preconditions (programming errors), in the manner of
// colmap's THROW_CHECK_*: they throw cmotion::CheckError carrying file, line
// and the failed condition. Expected failures on bad user input use
// cmotion::InputError (core/error.h) instead.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace cmotion {

/// A violated precondition or invariant: a bug in the caller or in cmotion.
class CheckError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {

[[noreturn]] void ThrowCheckError(const char* file, int line, const std::string& what);

/// Collects the optional message streamed after a failed CHECK.
class CheckMessage {
 public:
  CheckMessage(const char* file, int line, const char* condition) : file_(file), line_(line) {
    stream_ << "Check failed: " << condition;
  }
  template <typename T>
  CheckMessage& operator<<(const T& value) {
    if (!has_detail_) {
      stream_ << ": ";
      has_detail_ = true;
    }
    stream_ << value;
    return *this;
  }
  [[noreturn]] ~CheckMessage() noexcept(false) { ThrowCheckError(file_, line_, stream_.str()); }

 private:
  const char* file_;
  int line_;
  bool has_detail_ = false;
  std::ostringstream stream_;
};

}  // namespace internal
}  // namespace cmotion

/// CMOTION_CHECK(cond) << "detail";  throws CheckError when cond is false.
#define CMOTION_CHECK(condition) \
  if (condition) {               \
  } else                         \
    ::cmotion::internal::CheckMessage(__FILE__, __LINE__, #condition)

#define CMOTION_CHECK_OP(a, op, b)                                           \
  if ((a)op(b)) {                                                            \
  } else                                                                     \
    ::cmotion::internal::CheckMessage(__FILE__, __LINE__, #a " " #op " " #b) \
        << "(" << (a) << " vs " << (b) << ") "

#define CMOTION_CHECK_EQ(a, b) CMOTION_CHECK_OP(a, ==, b)
#define CMOTION_CHECK_NE(a, b) CMOTION_CHECK_OP(a, !=, b)
#define CMOTION_CHECK_LT(a, b) CMOTION_CHECK_OP(a, <, b)
#define CMOTION_CHECK_LE(a, b) CMOTION_CHECK_OP(a, <=, b)
#define CMOTION_CHECK_GT(a, b) CMOTION_CHECK_OP(a, >, b)
#define CMOTION_CHECK_GE(a, b) CMOTION_CHECK_OP(a, >=, b)
