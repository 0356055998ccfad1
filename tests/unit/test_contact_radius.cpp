// The conducting contact's radius (contact.conduction_radius): the DEM overlap's,
// and the real (Hertz) contact's for the force the contact spring carries.
#include "thermal/contact_radius.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
