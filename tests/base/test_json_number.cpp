// base::JsonNumber: JSON (RFC 8259) has no NaN and no infinity, so those are written as null and
// every finite double as itself.
#include <gtest/gtest.h>

#include <limits>

#include "dpem/base/json_number.hpp"

TEST(JsonNumber, NonFiniteValuesAreNullAndFiniteOnesThemselves) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(dpem::base::JsonNumber(std::numeric_limits<double>::quiet_NaN()).is_null());
  EXPECT_TRUE(dpem::base::JsonNumber(kInf).is_null());
  EXPECT_TRUE(dpem::base::JsonNumber(-kInf).is_null());
  EXPECT_EQ(dpem::base::JsonNumber(0.1).dump(), "0.1");
  EXPECT_EQ(dpem::base::JsonNumber(-2.5e-300).get<double>(), -2.5e-300);
}
