// The wear height (coupling/wear_measures.hpp): the height a worn volume takes off the
// body's lowest part, a cap of a sphere or a segment of a disk's rim, each the inverse
// of its closed-form volume or area.
#include "coupling/wear_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace abrade;

TEST(WearHeight, CapAndSegmentInvertTheirClosedForms) {
    const double r = 150e-6;
    for (const double h : {1e-9, 1e-6, 17e-6, 150e-6, 290e-6}) {
        const double cap = kPi * h * h * (3 * r - h) / 3;
        EXPECT_NEAR(coupling::cap_height_for_volume(r, cap), h, 1e-9 * r) << h;
        const double segment =
            r * r * std::acos(1 - h / r) - (r - h) * std::sqrt(2 * r * h - h * h);
        EXPECT_NEAR(coupling::segment_height_for_area(r, segment), h, 1e-9 * r) << h;
    }
    // Past the whole disk, its diameter; nothing worn, nothing.
    EXPECT_DOUBLE_EQ(coupling::segment_height_for_area(r, 4 * r * r), 2 * r);
    EXPECT_DOUBLE_EQ(coupling::segment_height_for_area(r, 0.0), 0.0);
}
