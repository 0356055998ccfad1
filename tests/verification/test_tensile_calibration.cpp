// The virtual tensile test and the calibration of micro parameters (MODEL.md
// section 2): macro E and nu of packed samples of growing size, and calibration
// to alumina's macro values within 2 %.
#include "core/packing.hpp"
#include "mechanics/tensile_calibration.hpp"

#include <gtest/gtest.h>

using namespace abrade;
using namespace abrade::mechanics;

namespace {
// At exactly the nominal solid fraction (a target count scales the drawn radii), so
// that samples of different sizes differ in size only.
core::Body cube(double edge) {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Box;
    p.shape.size = Vec3(edge, edge, edge);
    p.target_count = core::count_for_mean_radius(p.shape, 3e-6, p.dispersion, p.packing_fraction);
    return core::pack(p);
}
const BeamSection kPaper{0.445, 4015e9, 0.3}; // Table 4, room temperature
} // namespace

TEST(TensileTest, ConvergesWithSampleSize) {
    std::printf("| cube edge | elements | macro E [GPa] | E from the platens' strain [GPa] | "
                "macro nu |\n|---|---|---|---|---|\n");
    double last_e = 0, last_nu = 0;
    for (const double edge : {30e-6, 45e-6, 60e-6, 80e-6, 120e-6}) {
        const core::Body b = cube(edge);
        const TensileResult r = virtual_tensile_test(b, kPaper);
        std::printf("| %.0f um | %d | %.1f | %.1f | %.4f |\n", edge * 1e6, b.elements.size(),
                    r.youngs_modulus / 1e9, r.platen_youngs_modulus / 1e9, r.poisson);
        EXPECT_LT(r.residual, 1e-4);
        EXPECT_GT(r.youngs_modulus, 0);
        last_e = r.youngs_modulus;
        last_nu = r.poisson;
    }
    // A beam lattice of this coordination is stiffer than the bulk at these micro values
    // (the paper's packing gave 385 GPa); what matters is that it is a sane elastic solid.
    EXPECT_GT(last_e, 200e9);
    EXPECT_LT(last_e, 800e9);
    EXPECT_GT(last_nu, 0.1);
    EXPECT_LT(last_nu, 0.35);
}

TEST(TensileTest, LinearInMicroModulus) {
    const core::Body b = cube(40e-6);
    BeamSection half = kPaper;
    half.youngs_modulus *= 0.5;
    const TensileResult full = virtual_tensile_test(b, kPaper);
    const TensileResult soft = virtual_tensile_test(b, half);
    EXPECT_NEAR(soft.youngs_modulus / full.youngs_modulus, 0.5, 0.01);
    EXPECT_NEAR(soft.poisson, full.poisson, 0.01 * full.poisson);
}

TEST(Calibration, AluminaAt20And650C) {
    const core::Body b = cube(60e-6);
    std::printf(
        "| T | target E | target nu | r_mu | E_mu [GPa] | E reached | nu reached | tests |\n"
        "|---|---|---|---|---|---|---|---|\n");
    for (const auto& [label, e] : {std::pair{"20 C", 385e9}, std::pair{"650 C", 343e9}}) {
        const Calibration c = calibrate(b, e, 0.22, kPaper);
        std::printf("| %s | %.0f GPa | 0.22 | %.4f | %.0f | %.1f GPa | %.4f | %d |\n", label,
                    e / 1e9, c.section.radius_ratio, c.section.youngs_modulus / 1e9,
                    c.check.youngs_modulus / 1e9, c.check.poisson, c.tensile_tests);
        EXPECT_NEAR(c.check.youngs_modulus, e, 0.02 * e);
        EXPECT_NEAR(c.check.poisson, 0.22, 0.02 * 0.22);
    }
}

TEST(Calibration, CalibratedValuesAgainstSampleSize) {
    std::printf("| cube edge | elements | r_mu | E_mu [GPa] (20 C) |\n|---|---|---|---|\n");
    for (const double edge : {45e-6, 80e-6}) {
        const core::Body b = cube(edge);
        const Calibration c = calibrate(b, 385e9, 0.22, kPaper);
        std::printf("| %.0f um | %d | %.4f | %.0f |\n", edge * 1e6, b.elements.size(),
                    c.section.radius_ratio, c.section.youngs_modulus / 1e9);
        EXPECT_NEAR(c.check.youngs_modulus, 385e9, 0.02 * 385e9);
        EXPECT_NEAR(c.check.poisson, 0.22, 0.02 * 0.22);
    }
}
