// How the force kernels split their work over threads (core/thread_shares.hpp):
// the shares move toward equal times from measured ones, and no split changes a
// bit of the forces, so a kernel may follow the cores' speeds freely.
#include "core/packing.hpp"
#include "core/thread_shares.hpp"
#include "mechanics/cohesive_beams.hpp"
#include "mechanics/integrator.hpp"
#include "mechanics/wear_contacts.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>

using namespace abrade;
using namespace abrade::mechanics;

TEST(ThreadShares, MoveTowardEqualTimes) {
    core::ThreadShares shares(2);
    EXPECT_DOUBLE_EQ(shares.before(1), 0.5);
    // Thread 0 takes twice as long for the same work: at the end of the window it
    // should get a third, thread 1 two thirds.
    for (long call = 1; call <= core::ThreadShares::kWindow; ++call) {
        shares.record(0, 2e-6);
        shares.record(1, 1e-6);
        EXPECT_EQ(shares.update(), call == core::ThreadShares::kWindow) << "call " << call;
    }
    EXPECT_NEAR(shares.before(1), 1.0 / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(shares.before(2), 1.0);
    // Now both take equal times: nothing moves.
    for (long call = 1; call <= core::ThreadShares::kWindow; ++call) {
        shares.record(0, 1e-6);
        shares.record(1, 1e-6);
        EXPECT_FALSE(shares.update());
    }
    EXPECT_NEAR(shares.before(1), 1.0 / 3.0, 1e-12);
}

TEST(ThreadShares, SmallGainsDoNotMoveTheSplit) {
    core::ThreadShares shares(2);
    // 2 % apart: balancing would save 1 % of the slower thread's time, below kMinGain.
    for (long call = 1; call <= core::ThreadShares::kWindow; ++call) {
        shares.record(0, 1.02e-6);
        shares.record(1, 1.00e-6);
        EXPECT_FALSE(shares.update());
    }
    EXPECT_DOUBLE_EQ(shares.before(1), 0.5);
}

TEST(ThreadShares, NoThreadStarves) {
    core::ThreadShares shares(2);
    for (long call = 1; call <= core::ThreadShares::kWindow; ++call) {
        shares.record(0, 1.0);
        shares.record(1, 1e-9);
        shares.update();
    }
    EXPECT_GE(shares.before(1), 0.999 * core::ThreadShares::kMinShare / 2);
    EXPECT_THROW(shares.set({0.5, 0.0}), std::invalid_argument);
}

TEST(ThreadShares, SplitFindsTheShareBoundary) {
    // Costs 0, 1, 3, 6, 10 ... (element i costs i): the first index whose cost
    // reaches the fraction.
    const auto cost = [](Index i) { return static_cast<double>(i * (i + 1) / 2); };
    EXPECT_EQ(core::split_at(10, 0.0, cost), 0);
    EXPECT_EQ(core::split_at(10, 1.0, cost), 10);
    EXPECT_EQ(core::split_at(10, 0.5, cost), 7); // cost(10) = 55; cost(7) = 28 >= 27.5
}

namespace {
core::Body small_body() {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Sphere;
    p.shape.radius = 30e-6;
    p.target_count = 800;
    return core::pack(p);
}
// The body moved and turned at random, and lowered onto the plane z = 0.
ElementState disturbed(const core::Body& body) {
    ElementState s = ElementState::at_rest(body.elements, 1e13);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Index i = 0; i < s.size(); ++i) {
        s.x[i] += 2e-8 * Vec3(u(rng), u(rng), u(rng)) - Vec3(0, 0, 30e-6 - 1e-6);
        s.v[i] = 1e-3 * Vec3(u(rng), u(rng), u(rng));
        s.q[i] = Quat(Eigen::AngleAxisd(0.01 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
    }
    return s;
}
} // namespace

TEST(ThreadShares, BeamForcesDoNotDependOnTheSplit) {
    const core::Body body = small_body();
    const ElementState s = disturbed(body);
    omp_set_num_threads(1);
    CohesiveBeams one(body.beams, body.elements, BeamSection{});
    ElementState s1 = s;
    one.add_forces(s1);
    omp_set_num_threads(2);
    for (const std::vector<double>& split :
         {std::vector<double>{0.5, 0.5}, {0.15, 0.85}, {0.9, 0.1}}) {
        CohesiveBeams two(body.beams, body.elements, BeamSection{});
        two.set_thread_shares(split);
        ElementState s2 = s;
        two.add_forces(s2);
        EXPECT_EQ(s2.f, s1.f) << "split " << split[0];
        EXPECT_EQ(s2.torque, s1.torque) << "split " << split[0];
    }
    omp_set_num_threads(1);
}

TEST(ThreadShares, ContactForcesDoNotDependOnTheSplit) {
    const core::Body body = small_body();
    const ElementState s = disturbed(body);
    std::vector<unsigned char> third(static_cast<size_t>(s.size()), 0);
    for (Index i = 0; i < s.size(); i += 5)
        third[static_cast<size_t>(i)] = 1;
    // No beams: every listed pair is a contact, so the packing's overlaps and the
    // plane give forces on many elements.
    omp_set_num_threads(1);
    WearContacts one(body.elements.radius, ContactLaws::all());
    ElementState s1 = s;
    one.add_forces(s1, third, nullptr);
    Index touched = 0;
    for (Index i = 0; i < s.size(); ++i)
        touched += s1.f[i] != s.f[i] ? 1 : 0;
    ASSERT_GT(touched, s.size() / 2);
    ASSERT_GT(one.touching(), 0);
    omp_set_num_threads(2);
    for (const std::vector<double>& split :
         {std::vector<double>{0.5, 0.5}, {0.2, 0.8}, {0.95, 0.05}}) {
        WearContacts two(body.elements.radius, ContactLaws::all());
        two.set_thread_shares(split);
        ElementState s2 = s;
        two.add_forces(s2, third, nullptr);
        EXPECT_EQ(s2.f, s1.f) << "split " << split[0];
        EXPECT_EQ(two.plane_normal_force(), one.plane_normal_force()) << "split " << split[0];
    }
    omp_set_num_threads(1);
}

namespace {
// Pair friction's scenes: the disturbed packing spinning, every fifth element
// third body, and the laws with pair friction.
ElementState spinning(const core::Body& body) {
    ElementState s = disturbed(body);
    for (Index i = 0; i < s.size(); ++i)
        s.w[i] = Vec3(1e3 * static_cast<double>(i % 7), -2e3, 5e2 * static_cast<double>(i % 3));
    return s;
}
std::vector<unsigned char> every_fifth(const ElementState& s) {
    std::vector<unsigned char> third(static_cast<size_t>(s.size()), 0);
    for (Index i = 0; i < s.size(); i += 5)
        third[static_cast<size_t>(i)] = 1;
    return third;
}
ContactLaws with_pair_friction() {
    ContactLaws laws = ContactLaws::all();
    laws.pair_friction = PairFriction();
    return laws;
}
// The state after four evaluations of c's forces from s (the friction history grows).
ElementState evaluated(WearContacts& c, const ElementState& s,
                       const std::vector<unsigned char>& third) {
    c.set_time_step(1e-9);
    ElementState e = s;
    for (int k = 0; k < 4; ++k) {
        e.f.assign(e.f.size(), Vec3::Zero());
        e.torque.assign(e.torque.size(), Vec3::Zero());
        c.add_forces(e, third, nullptr);
    }
    return e;
}
} // namespace

// Pair friction: forces, torques and every friction spring's stretch after a few
// evaluations (the history grows) are the same bits on any split.
TEST(ThreadShares, PairFrictionDoesNotDependOnTheSplit) {
    const core::Body body = small_body();
    const ElementState s = spinning(body);
    const std::vector<unsigned char> third = every_fifth(s);
    const ContactLaws laws = with_pair_friction();
    const auto evaluate = [&](WearContacts& c) { return evaluated(c, s, third); };
    omp_set_num_threads(1);
    WearContacts one(body.elements.radius, laws);
    const ElementState s1 = evaluate(one);
    Index turned = 0;
    for (const Vec3& m : s1.torque)
        turned += m.isZero() ? 0 : 1;
    ASSERT_GT(turned, s.size() / 2);
    ASSERT_FALSE(one.shears().empty());
    omp_set_num_threads(2);
    for (const std::vector<double>& split :
         {std::vector<double>{0.5, 0.5}, {0.2, 0.8}, {0.95, 0.05}}) {
        WearContacts two(body.elements.radius, laws);
        two.set_thread_shares(split);
        const ElementState s2 = evaluate(two);
        EXPECT_EQ(s2.f, s1.f) << "split " << split[0];
        EXPECT_EQ(s2.torque, s1.torque) << "split " << split[0];
        const auto a = one.shears(), b = two.shears();
        ASSERT_EQ(a.size(), b.size());
        for (size_t k = 0; k < a.size(); ++k)
            EXPECT_TRUE(a[k].i == b[k].i && a[k].j == b[k].j && a[k].stretch == b[k].stretch) << k;
    }
    omp_set_num_threads(1);
}

// Pair friction's blocks of eight (AVX-512) and of four (AVX2): the same forces,
// torques and springs, bit for bit, on one thread and on two, with third-body
// elements (sticky pairs take the general path) and without (every block goes from
// the registers to the elements).
TEST(PairFriction, BlocksOfEightMatchBlocksOfFourInTheKernel) {
    const bool wide = pair_friction_wide();
    if (!set_pair_friction_wide(true)) GTEST_SKIP() << "this processor has no AVX-512";
    const core::Body body = small_body();
    const ElementState s = spinning(body);
    const ContactLaws laws = with_pair_friction();
    for (const bool with_third : {true, false}) {
        const std::vector<unsigned char> third =
            with_third ? every_fifth(s) : std::vector<unsigned char>(s.f.size(), 0);
        const auto evaluate = [&](bool eight, int threads) {
            set_pair_friction_wide(eight);
            omp_set_num_threads(threads);
            WearContacts c(body.elements.radius, laws);
            const ElementState e = evaluated(c, s, third);
            return std::pair(e, c.shears());
        };
        const auto [four, four_shears] = evaluate(false, 1);
        for (const int threads : {1, 2}) {
            const auto [eight, eight_shears] = evaluate(true, threads);
            EXPECT_EQ(eight.f, four.f) << with_third << " " << threads;
            EXPECT_EQ(eight.torque, four.torque) << with_third << " " << threads;
            ASSERT_EQ(eight_shears.size(), four_shears.size());
            for (size_t k = 0; k < four_shears.size(); ++k)
                EXPECT_TRUE(eight_shears[k].stretch == four_shears[k].stretch) << k;
        }
    }
    omp_set_num_threads(1);
    set_pair_friction_wide(wide);
}

// Pair friction's near pairs (the list within the list) change no bit: a body whose
// elements drift apart and together over 60 evaluations, so the near pairs are found
// again many times and the list rebuilt, and some of whose elements are removed
// halfway, gives the same forces, torques and springs
// at every evaluation with them as with every candidate through the filter, on one
// thread and on two.
static void near_pairs_change_no_bit(bool with_third) {
    const core::Body body = small_body();
    const ElementState s0 = spinning(body);
    ContactLaws laws = with_pair_friction();
    // A pull range past the near pairs' margin (0.1 R against 0.075 R), so a pair left
    // out by its distance alone would be missed.
    if (with_third) laws.adhesion->range = 0.2;
    const std::vector<unsigned char> third =
        with_third ? every_fifth(s0) : std::vector<unsigned char>(s0.f.size(), 0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Vec3> drift(s0.x.size());
    for (Vec3& d : drift)
        d = 3e-8 * Vec3(u(rng), u(rng), u(rng)); // 1 % of a radius per evaluation
    for (const int threads : {1, 2}) {
        omp_set_num_threads(threads);
        WearContacts near(body.elements.radius, laws), all(body.elements.radius, laws);
        all.set_near_pairs(false);
        near.set_time_step(1e-9);
        all.set_time_step(1e-9);
        ElementState a = s0, b = s0;
        for (int k = 0; k < 60; ++k) {
            const double sign = k % 40 < 20 ? 1.0 : -1.0;
            for (size_t i = 0; i < drift.size(); ++i) {
                a.x[i] += sign * drift[i];
                b.x[i] = a.x[i];
            }
            for (ElementState* e : {&a, &b}) {
                e->f.assign(e->f.size(), Vec3::Zero());
                e->torque.assign(e->torque.size(), Vec3::Zero());
                // Some elements leave the scene (their pairs' springs stay as they were).
                if (k == 25)
                    for (size_t i = 0; i < e->fixed.size(); i += 13)
                        e->fixed[i] |= Removed;
            }
            near.add_forces(a, third, nullptr);
            all.add_forces(b, third, nullptr);
            ASSERT_EQ(a.f, b.f) << "evaluation " << k << ", " << threads << " threads";
            ASSERT_EQ(a.torque, b.torque) << "evaluation " << k;
        }
        const auto sa = near.shears(), sb = all.shears();
        ASSERT_EQ(sa.size(), sb.size());
        for (size_t k = 0; k < sa.size(); ++k)
            EXPECT_TRUE(sa[k].stretch == sb[k].stretch) << k;
        EXPECT_GT(near.near_finds(), 8);
        EXPECT_GT(near.rebuilds(), 1);
        EXPECT_EQ(all.near_finds(), 0);
        std::printf("%s, %d thread(s): near pairs found %ld times, list built %ld times\n",
                    with_third ? "third body and adhesion" : "grain only", threads,
                    near.near_finds(), near.rebuilds());
    }
    omp_set_num_threads(1);
}
TEST(PairFriction, NearPairsChangeNoBit) {
    near_pairs_change_no_bit(false);
}
// With every fifth element third body and adhesion: sticky pairs pull from their
// range, and their blocks take the general path.
TEST(PairFriction, NearPairsChangeNoBitWithStickyPairs) {
    near_pairs_change_no_bit(true);
}

// A scene without beams runs the integrator's kick and drift and its second kick
// inside the contact kernel's parallel region (WearContacts::RangeWork): the same
// positions, velocities, angular velocities, forces and springs, bit for bit, as
// the three regions one after another, on one thread and on two with uneven
// splits, over steps that move the elements and grow the friction history.
TEST(ThreadShares, OneRegionStepMatchesThreeRegions) {
    const core::Body body = small_body();
    ElementState s = spinning(body);
    s.drop_orientations();
    for (Index i = 0; i < s.size(); ++i)
        s.v[i] =
            Vec3(0.3 * static_cast<double>(i % 5) - 0.6, 0.2, -0.1 * static_cast<double>(i % 3));
    const std::vector<unsigned char> third = every_fifth(s);
    const ContactLaws laws = with_pair_friction();
    const double dt = 1e-9;
    const Integrator verlet(s, {dt, 0.0});
    const std::vector<Vec3> load(static_cast<size_t>(s.size()), Vec3(0.0, 0.0, -1e-3));
    const auto run = [&](const std::vector<double>& split, bool fused) {
        WearContacts c(body.elements.radius, laws);
        c.set_time_step(dt);
        if (split.size() > 1) c.set_thread_shares(split);
        ElementState e = s;
        const WearContacts::RangeWork work{
            [&](Index from, Index to) { verlet.kick_drift_range(e, &load, from, to); },
            [&](Index from, Index to) { verlet.kick_range(e, from, to); }};
        std::vector<Index> ranges;
        for (int k = 0; k < 20; ++k) {
            if (fused) {
                c.add_forces(e, third, nullptr, &work);
            } else {
                c.element_ranges(ranges);
                verlet.kick_drift(e, &load, &ranges);
                c.add_forces(e, third, nullptr);
                verlet.kick(e, &ranges);
            }
        }
        return std::make_pair(e, c.shears());
    };
    omp_set_num_threads(1);
    const auto [ref, ref_shears] = run({1.0}, false);
    ASSERT_FALSE(ref_shears.empty());
    Index moved = 0;
    for (Index i = 0; i < s.size(); ++i)
        moved += ref.x[i] != s.x[i] ? 1 : 0;
    ASSERT_EQ(moved, s.size());
    const auto same = [&](const std::pair<ElementState, std::vector<WearContacts::Shear>>& r,
                          const char* what) {
        EXPECT_EQ(r.first.x, ref.x) << what;
        EXPECT_EQ(r.first.v, ref.v) << what;
        EXPECT_EQ(r.first.w, ref.w) << what;
        EXPECT_EQ(r.first.f, ref.f) << what;
        EXPECT_EQ(r.first.torque, ref.torque) << what;
        ASSERT_EQ(r.second.size(), ref_shears.size()) << what;
        for (size_t k = 0; k < ref_shears.size(); ++k)
            EXPECT_TRUE(r.second[k].i == ref_shears[k].i && r.second[k].j == ref_shears[k].j &&
                        r.second[k].stretch == ref_shears[k].stretch)
                << what << " " << k;
    };
    same(run({1.0}, true), "one thread, one region");
    omp_set_num_threads(2);
    same(run({0.5, 0.5}, true), "two threads, even");
    same(run({0.2, 0.8}, true), "two threads, 0.2 / 0.8");
    same(run({0.95, 0.05}, true), "two threads, 0.95 / 0.05");
    omp_set_num_threads(1);
}
