// The thermal radius (MODEL.md section 5): calibrated by the virtual conduction test
// on bulk bars, then checked on independent bars of the same size. Bulk means large
// enough that the measured K no longer depends on the sample: smaller bars read
// higher (README, "Thermal radius"). Every bar is packed at exactly the nominal
// solid fraction (conduction_bars.hpp). Too slow for the sanitizer build, which
// does not build this binary (tests/verification/CMakeLists.txt).
#include "conduction_bars.hpp"
#include "thermal/conduction_calibration.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace abrade;
using namespace abrade::thermal;

using test::constant_alumina;
using test::kAluminaK;

namespace {
// 100 x 100 x 150 um, 7,989 elements of 3 um mean radius.
core::Body bulk_bar(std::uint64_t seed) {
    return test::conduction_bar(Vec3(100e-6, 100e-6, 150e-6), seed);
}
} // namespace

TEST(ThermalCalibration, RadiusFromBulkBars) {
    const ThermalCalibration c = calibrate_thermal_radius({bulk_bar(1), bulk_bar(2), bulk_bar(3)},
                                                          constant_alumina(), kAluminaK);
    std::printf("thermal radius ratio %.4f from three 100 x 100 x 150 um bars: mean K %.2f W/mK\n",
                c.ratio, c.mean_conductivity);
    for (const ConductionResult& r : c.checks) {
        std::printf("  bar: K %.2f W/mK, profile deviation %.2f %% of the span\n", r.conductivity,
                    100 * r.profile_deviation);
        EXPECT_LT(r.profile_deviation, 0.02);
    }
    EXPECT_NEAR(c.mean_conductivity, kAluminaK, 1e-3 * kAluminaK);
    EXPECT_NEAR(c.ratio, test::published_thermal_radius(), 0.002)
        << "update thermal.radius_ratio and the README";
}

// The steady bar: a linear profile and the right flux within 2 %, on bars
// the calibration never saw, at the published ratio.
TEST(ThermalCalibration, IndependentBulkBarsConductWithinTwoPercent) {
    double mean = 0.0;
    for (std::uint64_t seed = 11; seed <= 13; ++seed) {
        const core::Body b = bulk_bar(seed);
        const ConductionResult r =
            virtual_conduction_test(b, constant_alumina(), test::published_thermal_radius());
        std::printf("100 x 100 x 150 um bar, seed %d (%d elements): K %.2f W/mK (%+.1f %%), "
                    "profile deviation %.2f %%\n",
                    static_cast<int>(seed), static_cast<int>(b.elements.size()), r.conductivity,
                    100 * (r.conductivity - kAluminaK) / kAluminaK, 100 * r.profile_deviation);
        EXPECT_LT(r.profile_deviation, 0.02);
        EXPECT_NEAR(r.conductivity, kAluminaK, 0.02 * kAluminaK);
        mean += r.conductivity / 3.0;
    }
    std::printf("mean of the three: %.2f W/mK (%+.1f %%)\n", mean,
                100 * (mean - kAluminaK) / kAluminaK);
}
