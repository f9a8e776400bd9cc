#include "cmotion/core/check.h"

#include <gtest/gtest.h>

#include "cmotion/core/error.h"

namespace cmotion {
namespace {

TEST(Check, PassingCheckDoesNothing) {
  EXPECT_NO_THROW(CMOTION_CHECK(1 + 1 == 2) << "never shown");
  EXPECT_NO_THROW(CMOTION_CHECK_LT(1, 2));
}

TEST(Check, FailingCheckThrowsWithLocationConditionAndDetail) {
  try {
    CMOTION_CHECK_EQ(3, 4) << "detail " << 7;
    FAIL() << "expected CheckError";
  } catch (const CheckError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("check_test.cc:"), std::string::npos) << what;
    EXPECT_NE(what.find("3 == 4"), std::string::npos) << what;
    EXPECT_NE(what.find("(3 vs 4)"), std::string::npos) << what;
    EXPECT_NE(what.find("detail 7"), std::string::npos) << what;
  }
}

TEST(InputError, WhatIsSubjectColonProblem) {
  const InputError e("a.png", "no such file");
  EXPECT_STREQ(e.what(), "a.png: no such file");
  EXPECT_EQ(e.subject(), "a.png");
  EXPECT_EQ(e.problem(), "no such file");
}

}  // namespace
}  // namespace cmotion
