// Pair friction (mechanics/contact_laws.hpp, effect pair_friction) against closed
// forms: a pressed pair pulled below the Coulomb limit sticks with its spring
// stretched by T / k_t; above it, it slides with (T - mu N) / m; an oblique
// collision of two spinning elements keeps linear and angular momentum to
// round-off and loses energy, never gains it.
#include "mechanics/integrator.hpp"
#include "mechanics/wear_contacts.hpp"
#include "tests/element_pair.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace abrade;
using namespace abrade::mechanics;

namespace {
constexpr double kR = 3e-6, kMass = 1e-12;

ContactLaws friction_laws(const ContactParams& p) {
    ContactLaws laws(p);
    laws.pairs = PairContact(p);
    laws.pair_friction = PairFriction(p);
    return laws;
}

ElementState two_elements(const Vec3& x1) {
    return test::two_elements(x1, kMass, kR, FixX | FixY | FixZ | FixRotation);
}

// Element 1 on element 0 (held, a thousand times larger: a nearly flat support,
// so that sliding does not tilt the normal), pressed with N along -z and pulled
// with T along +x, its rotation held (else it rolls, which no spring resists).
constexpr double kSupport = 1e-3;
struct PressedPair {
    ContactParams p;
    ElementState s;
    WearContacts contacts;
    double dt;
    PressedPair(double normal, double pull, double damping)
        : s(two_elements(Vec3(0, 0, kSupport + kR - normal / ContactParams{}.stiffness))),
          contacts({kSupport, kR}, friction_laws(p)), dt(0.05 * std::sqrt(kMass / p.stiffness)),
          n(normal), t(pull), verlet(s, {dt, damping}) {
        s.fixed[1] = FixRotation;
        contacts.set_time_step(dt);
        forces();
    }
    void forces() {
        s.f = {Vec3::Zero(), Vec3(t, 0, -n)};
        s.torque.assign(2, Vec3::Zero());
        contacts.add_forces(s, {0, 0}, nullptr);
    }
    void run(int steps) {
        for (int k = 0; k < steps; ++k) {
            verlet.kick_drift(s);
            forces();
            verlet.kick(s);
        }
    }
    double n, t;
    Integrator verlet;
};
} // namespace

// The contact's force on element 1, split along the line of centres and across it.
std::pair<double, double> normal_and_tangential(const PressedPair& pair) {
    const Vec3 contact = pair.s.f[1] - Vec3(pair.t, 0, -pair.n);
    const Vec3 n = (pair.s.x[1] - pair.s.x[0]).normalized();
    return {contact.dot(n), (contact - contact.dot(n) * n).norm()};
}

TEST(PairFriction, SticksBelowTheLimitWithTheSpringsStretch) {
    const double normal = 1e-2, mu = ContactParams{}.friction_grain, pull = 0.5 * mu * normal;
    PressedPair pair(normal, pull, 0.3); // damped: the static state
    pair.run(40000);
    const double kt = pair.p.tangential_ratio * pair.p.stiffness;
    EXPECT_NEAR(pair.s.x[1].x(), pull / kt, 1e-3 * pull / kt);
    EXPECT_LT(pair.s.v[1].norm(), 1e-9);
    const auto [fn, ft] = normal_and_tangential(pair);
    EXPECT_LT(ft, 0.6 * mu * fn); // held by the spring, below the limit
    const auto shears = pair.contacts.shears();
    ASSERT_EQ(shears.size(), 1u);
    EXPECT_NEAR(shears[0].stretch.x(), pull / kt, 1e-3 * pull / kt);
}

TEST(PairFriction, SlidesAboveTheLimitAtTheCoulombForce) {
    const double normal = 1e-2, mu = ContactParams{}.friction_grain, pull = 1.5 * mu * normal;
    PressedPair pair(normal, pull, 0.0);
    pair.run(100); // the spring reaches its limit (about 45 steps) and the pair slips
    const double x0 = pair.s.x[1].x(), v0 = pair.s.v[1].x();
    double worst = 0.0;
    const int steps = 100;
    for (int k = 0; k < steps; ++k) {
        pair.run(1);
        const auto [fn, ft] = normal_and_tangential(pair);
        worst = std::max(worst, std::abs(ft / fn - mu));
    }
    EXPECT_LT(worst, 1e-9); // at the Coulomb limit, every step
    // The net force T - mu N accelerates it, far past the spring's stretch at the
    // limit (the support's curvature tilts the normal by 1e-4 over these steps).
    const double time = steps * pair.dt, a = (pull - mu * normal) / kMass;
    EXPECT_NEAR((pair.s.v[1].x() - v0) / time, a, 2e-3 * a);
    EXPECT_GT(pair.s.x[1].x() - x0,
              0.5 * mu * normal / (pair.p.tangential_ratio * pair.p.stiffness));
}

TEST(PairFriction, ObliqueCollisionKeepsMomentumAndLosesEnergy) {
    ContactParams p;
    ElementState s = two_elements(Vec3(2.05 * kR, 0.6 * kR, 0.2 * kR));
    s.fixed = {0, 0};
    s.v = {Vec3(10, 2, 0), Vec3(-10, -5, 1.5)};
    s.w = {Vec3(0, 0, 1.5e6), Vec3(5e5, -1e6, 0)};
    s.mass[1] = 2 * kMass;
    s.inertia[1] = 0.4 * s.mass[1] * kR * kR;
    WearContacts contacts({kR, kR}, friction_laws(p));
    const double dt = 0.02 * std::sqrt(kMass / p.stiffness);
    contacts.set_time_step(dt);
    const Integrator verlet(s, {dt, 0.0});
    const auto forces = [&] {
        s.f.assign(2, Vec3::Zero());
        s.torque.assign(2, Vec3::Zero());
        contacts.add_forces(s, {0, 0}, nullptr);
    };
    forces();
    const Vec3 p0 = s.linear_momentum(), l0 = s.angular_momentum();
    const double e0 = s.kinetic_energy();
    double p_scale = 0, l_scale = 0;
    for (Index i = 0; i < 2; ++i) {
        p_scale += s.mass[i] * s.v[i].norm();
        l_scale += s.inertia[i] * s.w[i].norm() + s.mass[i] * (s.x[i].cross(s.v[i])).norm();
    }
    bool touched = false, slipped_torque = false;
    double worst_gain = 0.0;
    for (int k = 0; k < 6000; ++k) {
        verlet.kick_drift(s);
        forces();
        verlet.kick(s);
        touched = touched || contacts.touching_pairs(s, nullptr).size() == 1;
        slipped_torque = slipped_torque || s.torque[0].norm() > 0;
        const double e = s.kinetic_energy() + contacts.stored_energy(s, nullptr);
        worst_gain = std::max(worst_gain, (e - e0) / e0);
    }
    ASSERT_TRUE(touched);
    ASSERT_TRUE(slipped_torque); // friction acted and turned the elements
    EXPECT_LT((s.linear_momentum() - p0).norm(), 1e-12 * p_scale);
    EXPECT_LT((s.angular_momentum() - l0).norm(), 1e-12 * l_scale);
    EXPECT_LT(worst_gain, 1e-3); // Verlet's bounded fluctuation, no gain
    const double e_end = s.kinetic_energy();
    EXPECT_LT(e_end, 0.999 * e0); // the dashpots and the slip took some
    std::printf(
        "oblique collision: kinetic energy %.4g of the start's, spins %.4g and %.4g rad/s\n",
        e_end / e0, s.w[0].norm(), s.w[1].norm());
}

// The block kernels (mechanics/pair_friction_kernel.hpp: four lanes at a time with
// AVX2, eight with AVX-512 where the processor has it) compute, lane by lane, the
// scalar lane's operations in its order: the same bits for every output and every
// advanced stretch, on random pairs that stick, slip, touch or not, and in blocks
// of one to eight whose pairs belong to one or two lower elements (a block may span
// rows). Each path the processor has is checked. (Without AVX2 both are the scalar
// lane, and this checks the block's bookkeeping.)
static void blocks_match_one_at_a_time() {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto vec = [&](double scale) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * scale; };
    constexpr int kOthers = 9;
    constexpr int kLower[2] = {0, kOthers + 1}; // the two lower elements
    std::vector<Vec3> x(kOthers + 2), v(kOthers + 2), w(kOthers + 2);
    std::vector<double> radius(kOthers + 2);
    long slipped = 0, stuck = 0, apart = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const FrictionRow row{1e6, 2.857e5, 1.0 / 2.857e5, 1e-9};
        for (const int i : kLower)
            x[i] = vec(1e-6), v[i] = vec(0.1), w[i] = vec(1e4), radius[i] = kR * (1 + 0.2 * u(rng));
        std::vector<FrictionPair> pair(kOthers);
        std::vector<Vec3> stretch(kOthers), stretch_ref;
        FrictionLanes lanes;
        lanes.count = 1 + trial % kFrictionLanes;
        for (int k = 0; k < lanes.count; ++k) {
            const int i = kLower[trial % 3 == 0 && u(rng) > 0 ? 1 : 0];
            const int j = 1 + static_cast<int>((u(rng) + 1) * 4.49);
            radius[j] = kR * (1 + 0.2 * u(rng));
            const Vec3 dir = vec(1.0).normalized();
            x[j] = x[i] + dir * (radius[i] + radius[j]) * (1 + 0.02 * u(rng));
            v[j] = vec(0.1), w[j] = vec(1e4);
            pair[k] = {radius[i] + radius[j] - 1e-9 * (1 + u(rng)), 1.0 / (radius[i] + radius[j]),
                       1e-6 * (1 + u(rng)), 5e-7 * (1 + u(rng))};
            stretch[k] = vec(1e-8);
            lanes.lane[k] = {i, j, k, &pair[k], nullptr};
            lanes.mu[k] = 0.5 * (1 + u(rng));
        }
        stretch_ref = stretch;
        for (int k = 0; k < lanes.count; ++k)
            lanes.lane[k].stretch = &stretch[k];
        FrictionOut fast, ref;
        friction_block(row, lanes, x.data(), v.data(), w.data(), radius.data(), fast);
        ref.touching = 0;
        for (int k = 0; k < lanes.count; ++k) {
            const Index i = lanes.lane[k].i, j = lanes.lane[k].j;
            const Vec3 before = stretch_ref[k];
            friction_lane(row, {x[i], v[i], w[i], radius[i]}, {x[j], v[j], w[j], radius[j]},
                          pair[k], lanes.mu[k], stretch_ref[k], ref, k);
            if (!(ref.touching & (1u << k)))
                ++apart;
            else if (stretch_ref[k].norm() < before.norm())
                ++slipped;
            else
                ++stuck;
        }
        ASSERT_EQ(fast.touching, ref.touching) << "trial " << trial;
        for (int k = 0; k < lanes.count; ++k) {
            for (int a = 0; a < 3; ++a) {
                ASSERT_EQ(fast.normal[a][k], ref.normal[a][k]) << "trial " << trial;
                ASSERT_EQ(fast.moment[a][k], ref.moment[a][k]) << "trial " << trial;
                ASSERT_EQ(fast.n[a][k], ref.n[a][k]) << "trial " << trial;
                ASSERT_EQ(stretch[k][a], stretch_ref[k][a]) << "trial " << trial;
            }
            ASSERT_EQ(fast.gap[k], ref.gap[k]);
            ASSERT_EQ(fast.dist[k], ref.dist[k]);
        }
    }
    // Every branch of the law was taken many times.
    EXPECT_GT(slipped, 1000);
    EXPECT_GT(stuck, 1000);
    EXPECT_GT(apart, 1000);
}

TEST(PairFriction, BlocksMatchOneAtATimeBitForBit) {
    const bool wide = pair_friction_wide();
    set_pair_friction_wide(false);
    blocks_match_one_at_a_time();
    if (set_pair_friction_wide(true))
        blocks_match_one_at_a_time();
    else
        std::printf("this processor has no AVX-512: the eight-lane path is not checked\n");
    set_pair_friction_wide(wide);
}
