// The conducting contact's radius (contact.conduction_radius): the DEM overlap's,
// and the real (Hertz) contact's for the force the contact spring carries.
#include "thermal/contact_radius.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using abrade::thermal::ContactRadius;

TEST(ContactRadius, OverlapIsTheSpheresIntersection) {
    EXPECT_DOUBLE_EQ(ContactRadius{}(1.5e-6, 4e-8), std::sqrt(1.5e-6 * 4e-8));
}

// Two alike alumina spheres under F: Hertz gives a = (3 F R / 4 E*)^(1/3) and the
// overlap delta = a^2 / R. A contact spring as stiff as that contact's secant,
// kappa = F / delta, overlaps by delta too, so both radii must agree; a spring ten
// times softer overlaps ten times more, and the real radius stays Hertz's.
TEST(ContactRadius, HertzRadiusIsTheRealContactsForTheSpringsForce) {
    const double e = 385e9, nu = 0.22, r_eff = 1.45e-6, force = 0.05;
    const double e_star = e / (2 * (1 - nu * nu));
    const double a = std::cbrt(3 * force * r_eff / (4 * e_star)), delta = a * a / r_eff;
    const double kappa = force / delta;
    EXPECT_NEAR(ContactRadius::hertz(kappa, e, nu)(r_eff, delta), a, 1e-12 * a);
    EXPECT_NEAR(ContactRadius{}(r_eff, delta), a, 1e-12 * a);
    const double soft = kappa / 10, soft_delta = force / soft;
    EXPECT_NEAR(ContactRadius::hertz(soft, e, nu)(r_eff, soft_delta), a, 1e-12 * a);
    EXPECT_NEAR(ContactRadius{}(r_eff, soft_delta), std::sqrt(10.0) * a, 1e-12 * a);
}

// The real-contact mapping of a settled patch on the workpiece (summary.json's
// settle_real_contact_radius_um): Hertz's radius per element under its own force.
TEST(ContactRadius, HertzOfASphereOnAFlat) {
    // 10 N on a 10 mm sphere, E* = 115 GPa: a = (3 * 10 * 0.01 / 4.6e11)^(1/3).
    EXPECT_NEAR(abrade::thermal::hertz_radius(10.0, 0.01, 1.15e11), 8.67204e-5, 1e-10);
}

TEST(ContactRadius, RealPatchSumsEachElementsOwnArea) {
    const double e_star = 1.5e11, r = 1.5e-6;
    const double a1 = abrade::thermal::hertz_radius(1e-3, r, e_star);
    // Eight times the force: twice the radius, four times the area; an element that
    // does not touch (no force) adds nothing.
    const double patch = abrade::thermal::real_patch_radius({1e-3, 8e-3, 0.0}, {r, r, r}, e_star);
    EXPECT_NEAR(patch, a1 * std::sqrt(5.0), 1e-12 * a1);
    // Split one force n ways and the real area grows as n^(1/3): a patch of many
    // small contacts holds more real area than one.
    const std::vector<double> eight(8, 1e-3);
    EXPECT_NEAR(abrade::thermal::real_patch_radius(eight, std::vector<double>(8, r), e_star),
                std::sqrt(8.0) * a1, 1e-12 * a1);
}
