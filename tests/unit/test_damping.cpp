// Damping::apply against the Eigen expressions it was written in first: the same
// bits for every combination of held degrees of freedom, velocities of either sign
// and zero, in a moving frame or not, on one thread and two.
#include "mechanics/damping.hpp"
#include "mechanics/time_step.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>
#include <vector>

using namespace abrade;
using namespace abrade::mechanics;

namespace {
bool same_bits(const Vec3& a, const Vec3& b) {
    return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

// The loop as it was first written; returns each element's power, in the set's
// order.
std::vector<double> reference_apply(const Damping& d, ElementState& s, const DampingFrame* frame) {
    const auto sign = [](double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; };
    std::vector<double> power;
    for (const Index i : d.set) {
        const Vec3 v = frame && (*frame->members)[static_cast<size_t>(i)]
                           ? Vec3(s.v[i] - frame->velocity)
                           : s.v[i];
        Vec3 df = -d.viscous * s.mass[i] * v;
        Vec3 dm = -d.viscous * s.inertia[i] * s.w[i];
        const unsigned char held = s.fixed[i];
        for (int a = 0; a < 3; ++a) {
            if (held & (FixX << a))
                df[a] = 0.0;
            else
                df[a] -= d.local * std::abs(s.f[i][a]) * sign(v[a]);
            if (held & FixRotation)
                dm[a] = 0.0;
            else
                dm[a] -= d.local * std::abs(s.torque[i][a]) * sign(s.w[i][a]);
        }
        s.f[i] += df;
        s.torque[i] += dm;
        power.push_back(df.dot(v) + dm.dot(s.w[i]));
    }
    return power;
}

// A component of either sign, or zero (one in five).
double component(std::mt19937_64& rng, double scale) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double x = u(rng);
    return std::abs(x) < 0.2 ? 0.0 : scale * x;
}
Vec3 vector(std::mt19937_64& rng, double scale) {
    return {component(rng, scale), component(rng, scale), component(rng, scale)};
}

ElementState random_state(std::mt19937_64& rng, Index n) {
    ElementState s;
    std::uniform_real_distribution<double> u(0.5, 2.0);
    for (Index i = 0; i < n; ++i) {
        s.x.push_back(Vec3::Zero());
        s.v.push_back(vector(rng, 1e-2));
        s.w.push_back(vector(rng, 1e3));
        s.f.push_back(vector(rng, 1e-3));
        s.torque.push_back(vector(rng, 1e-9));
        s.mass.push_back(1e-12 * u(rng));
        s.inertia.push_back(1e-23 * u(rng));
        s.fixed.push_back(static_cast<unsigned char>(i % 16));
    }
    return s;
}
} // namespace

TEST(Damping, ApplyHasTheBitsOfEigensExpressions) {
    const Index n = 203;
    std::vector<unsigned char> members(static_cast<size_t>(n));
    for (Index i = 0; i < n; ++i)
        members[static_cast<size_t>(i)] = static_cast<unsigned char>(i % 3 != 0);
    const DampingFrame frame{Vec3(2e-3, 0.0, -1e-3), &members};
    for (const int threads : {1, 2})
        for (const DampingFrame* f : {static_cast<const DampingFrame*>(nullptr), &frame}) {
            std::mt19937_64 rng(17);
            ElementState a = random_state(rng, n);
            ElementState b = a;
            Damping d{0.7, 3e4, {}, {}};
            for (Index i = n - 1; i >= 0; i -= 2) // not in index order, not every element
                d.set.push_back(i);
            omp_set_num_threads(threads);
            const double power = d.apply(a, f);
            omp_set_num_threads(1);
            const std::vector<double> expected = reference_apply(d, b, f);
            double sum = 0.0;
            for (size_t k = 0; k < expected.size(); ++k) {
                ASSERT_EQ(std::memcmp(&d.power_[k], &expected[k], sizeof sum), 0)
                    << k << ": " << d.power_[k] << " against " << expected[k];
                sum += expected[k];
            }
            EXPECT_EQ(std::memcmp(&power, &sum, sizeof sum), 0) << power << " " << sum;
            EXPECT_LT(power, 0.0);
            for (Index i = 0; i < n; ++i) {
                ASSERT_TRUE(same_bits(a.f[i], b.f[i])) << i;
                ASSERT_TRUE(same_bits(a.torque[i], b.torque[i])) << i;
            }
        }
}

// The critical step with viscous damping: unchanged without it, the damped oscillator's
// bound (2 / omega)(sqrt(1 + zeta^2) - zeta) with it, 2 / beta for a drag far above
// the stiffness.
TEST(Damping, ViscousDampingShortensTheCriticalStep) {
    const CriticalStep undamped{1e-6, 3, false};
    EXPECT_EQ(with_viscous_damping(undamped, 0.0).dt, 1e-6);
    const double omega = 2.0 / 1e-6, beta = omega; // zeta = 1/2
    EXPECT_NEAR(with_viscous_damping(undamped, beta).dt, 1e-6 * (std::sqrt(1.25) - 0.5), 1e-18);
    EXPECT_NEAR(with_viscous_damping(undamped, 1e12).dt, 2.0 / 1e12, 1e-6 * 2.0 / 1e12);
    EXPECT_EQ(with_viscous_damping(undamped, beta).element, 3);
    EXPECT_EQ(with_viscous_damping(CriticalStep{}, 1e6).dt, kInf); // nothing to bound
}
