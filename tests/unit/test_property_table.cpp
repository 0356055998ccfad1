#include "thermal/property_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using abrade::thermal::PropertyTable;

static double kInf() {
    return std::numeric_limits<double>::infinity();
}

namespace {
// Alumina conductivity, Table 2 of the paper (20, 200, 650 C in K).
PropertyTable conductivity() {
    return {{293.15, 473.15, 923.15}, {37.0, 20.0, 9.0}};
}
} // namespace

TEST(PropertyTable, LinearBetweenPoints) {
    const PropertyTable k = conductivity();
    EXPECT_DOUBLE_EQ(k(293.15), 37.0);
    EXPECT_DOUBLE_EQ(k(473.15), 20.0);
    EXPECT_NEAR(k(383.15), 28.5, 1e-12); // half way, first segment
    EXPECT_NEAR(k(698.15), 14.5, 1e-12); // half way, second segment
    EXPECT_NEAR(k.slope(383.15), -17.0 / 180.0, 1e-15);
}

TEST(PropertyTable, HeldAtTheEndsOutside) {
    const PropertyTable k = conductivity();
    EXPECT_DOUBLE_EQ(k(200.0), 37.0);
    EXPECT_DOUBLE_EQ(k(2000.0), 9.0);
    EXPECT_FALSE(k.covers(2000.0));
    EXPECT_TRUE(k.covers(500.0));
    EXPECT_DOUBLE_EQ(k.slope(2000.0), 0.0);
}

TEST(PropertyTable, SinglePointIsConstant) {
    const PropertyTable rho({293.15}, {3900.0});
    EXPECT_DOUBLE_EQ(rho(1000.0), 3900.0);
}

TEST(PropertyTable, RefusesBadTables) {
    EXPECT_THROW(PropertyTable({300.0, 300.0}, {1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(PropertyTable({400.0, 300.0}, {1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(PropertyTable({300.0, 400.0}, {1.0}), std::invalid_argument);
    EXPECT_THROW(PropertyTable({}, {}), std::invalid_argument);
}

TEST(PropertyTable, InfiniteValuesStepAtAPoint) {
    // A strength table: unbreakable below 200 C, 1 GPa from 200 C on.
    const PropertyTable s({293.15, 473.05, 473.15, 923.15}, {kInf(), kInf(), 1e9, 1e9});
    EXPECT_TRUE(std::isinf(s(300.0)));
    EXPECT_TRUE(std::isinf(s(473.1)));
    EXPECT_DOUBLE_EQ(s(473.15), 1e9);
    EXPECT_DOUBLE_EQ(s(600.0), 1e9);
    EXPECT_THROW(PropertyTable({300.0}, {std::nan("")}), std::invalid_argument);
}
