// Student-t quantiles against the printed tables (e.g. Abramowitz & Stegun, table 26.10).
#include <gtest/gtest.h>

#include "arches/errors.h"
#include "arches/normal_distribution.h"
#include "arches/student_t.h"

using namespace arches;

TEST(StudentT, QuantilesMatchTheTables) {
    EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706, 1e-3);
    EXPECT_NEAR(student_t_quantile(0.975, 2), 4.303, 1e-3);
    EXPECT_NEAR(student_t_quantile(0.975, 4), 2.776, 1e-3);
    EXPECT_NEAR(student_t_quantile(0.995, 5), 4.032, 1e-3);
    EXPECT_NEAR(student_t_quantile(0.025, 4), -2.776, 1e-3);  // symmetric
    // Many degrees of freedom: the normal quantile, to O(1/dof).
    EXPECT_NEAR(student_t_quantile(0.975, 1e5), normal_quantile(0.975), 1e-4);
    EXPECT_NEAR(student_t_cdf(0.0, 3), 0.5, 1e-15);
    EXPECT_NEAR(student_t_cdf(1.0, 1), 0.75, 1e-9);  // Cauchy: 1/2 + atan(1)/pi
    EXPECT_THROW(student_t_quantile(1.0, 3), InvalidParameter);
    EXPECT_THROW(student_t_quantile(0.9, 0.5), InvalidParameter);
}
