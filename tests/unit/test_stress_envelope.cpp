// The element-stress criterion screens its beams with an upper bound of Coulomb-Mohr's
// sigma_1 - r sigma_3 (mechanics/stress_envelope.hpp): it must never fall under the
// eigenvalues' value (a beam screened out that would break would change the run), and
// it must be tight where the grain is, under compression, or it screens nothing.
#include "mechanics/stress_envelope.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace abrade::mechanics;
using abrade::kInf;

namespace {
using Sym3 = std::array<double, 6>;

// R diag(s) R^T for a rotation R about the axis (1, 2, 3) by angle a.
Sym3 rotated(const Eigen::Vector3d& s, double a) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(a, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    const Eigen::Matrix3d m = r * s.asDiagonal() * r.transpose();
    return {m(0, 0), m(1, 1), m(2, 2), m(1, 2), m(0, 2), m(0, 1)};
}
} // namespace

TEST(StressEnvelope, BoundNeverUnderTheEigenvalues) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_real_distribution<double> scale(-3.0, 10.0);
    long tight = 0;
    constexpr int kDraws = 200000;
    for (int n = 0; n < kDraws; ++n) {
        Sym3 t;
        const double s = std::pow(10.0, scale(rng));
        for (double& c : t)
            c = s * u(rng);
        // A quarter of the draws near a double or triple eigenvalue, where the direct
        // eigenvalues lose digits, a quarter uniaxial (a double root).
        if (n % 4 == 1) t = rotated(s * Eigen::Vector3d(1.0, 1.0 + 1e-9 * u(rng), u(rng)), u(rng));
        if (n % 4 == 2) t = rotated(s * Eigen::Vector3d(1.0, 1.0, 1.0 + 1e-12 * u(rng)), u(rng));
        if (n % 4 == 3)
            t = rotated(s * Eigen::Vector3d(0.0, 0.0, u(rng)), 3.0 * u(rng)); // uniaxial
        for (const double r : {0.0, 1.0 / 500, 1.0 / 2.6, 1.0}) {
            const double exact = coulomb_mohr_of(t, r);
            for (const bool refine : {false, true}) {
                ASSERT_GE(screening_bound(t, r, false, -kInf, refine).bound, exact)
                    << n << " r " << r;
                ASSERT_GE(screening_bound(t, r, true, -kInf, refine).bound, exact)
                    << n << " r " << r;
                ASSERT_GE(screening_bound(t, 1.0, true, -kInf, refine).bound, exact) << n;
            }
        }
        const double scale_of =
            std::abs(coulomb_mohr_of(t, 0.0)) + std::abs(coulomb_mohr_of(t, 1.0));
        if (screening_bound(t, 0.2, false, -kInf, true).bound - coulomb_mohr_of(t, 0.2) <
            0.01 * scale_of)
            ++tight;
    }
    std::printf("bound within 1 %% of the envelope's scale: %.2f %% of draws\n",
                100.0 * static_cast<double>(tight) / kDraws);
    EXPECT_GT(tight, kDraws * 99 / 100);
}

// A rotated uniaxial compression (the grain's state under its load): sigma_1 is 0,
// Gershgorin's discs put it far above and the deviatoric norm a third of the stress
// above; Newton's steps bring it within 1 % of the stress.
TEST(StressEnvelope, TightOnARotatedCompression) {
    for (const double a : {0.3, 0.9, 1.7}) {
        const Sym3 t = rotated(Eigen::Vector3d(0.0, 0.0, -300e6), a);
        const Extremes e = principal_bounds(t);
        EXPECT_GE(e.hi, 0.0);
        EXPECT_LT(e.hi, 0.01 * 300e6) << a;
        EXPECT_LE(e.lo, -300e6);
        EXPECT_GT(e.lo, -300e6 * 1.01) << a;
        // m 500, the cold grain's ratio: the bound within 1 % of the envelope.
        const double exact = coulomb_mohr_of(t, 1.0 / 500);
        EXPECT_NEAR(screening_bound(t, 1.0 / 500, false, -kInf, true).bound, exact, 0.01 * 300e6)
            << a;
        // Where Gershgorin's bound already clears the strength, it is taken as it is.
        const Screened loose = screening_bound(t, 1.0 / 500, false, 1e12, true);
        EXPECT_FALSE(loose.refined);
        const Screened cleared = screening_bound(t, 1.0 / 500, false, 10e6, true);
        EXPECT_TRUE(cleared.refined && cleared.cleared) << cleared.bound;
    }
}
