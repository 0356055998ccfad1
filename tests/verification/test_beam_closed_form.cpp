// One cohesive beam against Euler-Bernoulli closed forms: tension, a cantilever
// under a tip force and under a tip moment, torsion, and objectivity.
#include "core/packing.hpp"
#include "mechanics/cohesive_beams.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>

using namespace abrade;
using namespace abrade::mechanics;

namespace {

constexpr double kR = 3e-6, kE = 4015e9, kNu = 0.3, kRatio = 0.445;

struct Pair {
    core::ElementStore elements;
    core::BeamStore store;
    ElementState s;
    Pair() {
        elements.radius = {kR, kR};
        elements.position = {Vec3::Zero(), Vec3(2 * kR, 0, 0)};
        store.i = {0};
        store.j = {1};
        store.length0 = {2 * kR};
        s = ElementState::at_rest(elements, 1e13);
    }
    double length() const { return 2 * kR; }
    double rb() const { return kRatio * kR; }
    double area() const { return kPi * rb() * rb(); }
    double inertia() const { return 0.25 * kPi * std::pow(rb(), 4); }
    double shear_modulus() const { return kE / (2 * (1 + kNu)); }
    // Force and moment on element 1 for its displacement u and rotation vector theta.
    std::pair<Vec3, Vec3> load_on_end(const Vec3& u, const Vec3& theta) {
        CohesiveBeams beams(store, elements, {kRatio, kE, kNu});
        s.x[1] = elements.position[1] + u;
        const double a = theta.norm();
        s.q[1] = a > 0 ? Quat(Eigen::AngleAxisd(a, theta / a)) : Quat::Identity();
        for (auto& f : s.f)
            f.setZero();
        for (auto& t : s.torque)
            t.setZero();
        beams.add_forces(s);
        return {s.f[1], s.torque[1]};
    }
    // Static equilibrium of element 1 (element 0 clamped) under an external load, by
    // Newton's method with a finite-difference Jacobian.
    std::pair<Vec3, Vec3> solve(const Vec3& force, const Vec3& moment) {
        Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
        const double scale_u = 1e-14, scale_t = 1e-9;
        auto residual = [&](const Eigen::Matrix<double, 6, 1>& y) {
            const auto [f, m] = load_on_end(y.head<3>(), y.tail<3>());
            Eigen::Matrix<double, 6, 1> r;
            r << f + force, (m + moment) / length();
            return r;
        };
        for (int it = 0; it < 30; ++it) {
            const auto r0 = residual(x);
            Eigen::Matrix<double, 6, 6> jac;
            for (int c = 0; c < 6; ++c) {
                Eigen::Matrix<double, 6, 1> y = x;
                const double h = c < 3 ? scale_u : scale_t;
                y[c] += h;
                jac.col(c) = (residual(y) - r0) / h;
            }
            const Eigen::Matrix<double, 6, 1> dx = jac.fullPivLu().solve(-r0);
            x += dx;
            if (dx.head<3>().norm() < 1e-22 && dx.tail<3>().norm() < 1e-16) break;
        }
        return {x.head<3>(), x.tail<3>()};
    }
};

// Does the beam break at this strength, under the loads of p's state?
bool breaks_at(CohesiveBeams& beams, Pair& p, double strength) {
    beams.set_strength(0, strength);
    for (auto& f : p.s.f)
        f.setZero();
    for (auto& t : p.s.torque)
        t.setZero();
    beams.add_forces(p.s);
    return !beams.apply_failure(1e-6).empty();
}

void expect_rel(double got, double want, double rel) {
    EXPECT_NEAR(got, want, rel * std::abs(want)) << "got " << got << " want " << want;
}

} // namespace

TEST(BeamClosedForm, Tension) {
    Pair p;
    const double strain = 1e-5;
    const auto [f, m] = p.load_on_end(Vec3(strain * p.length(), 0, 0), Vec3::Zero());
    expect_rel(f.x(), -kE * p.area() * strain, 1e-9);
    EXPECT_NEAR(f.tail<2>().norm(), 0.0, 1e-12 * std::abs(f.x()));
    EXPECT_NEAR(m.norm(), 0.0, 1e-20);
    // and the displacement under a known axial load
    const double load = 1e-3;
    const auto [u, t] = p.solve(Vec3(load, 0, 0), Vec3::Zero());
    expect_rel(u.x(), load * p.length() / (kE * p.area()), 1e-6);
}

TEST(BeamClosedForm, CantileverTipForce) {
    Pair p;
    const double load = 1e-6; // N: deflection/length ~ 1e-6, small deflection
    const double ei = kE * p.inertia(), l = p.length();
    const auto [u, t] = p.solve(Vec3(0, load, 0), Vec3::Zero());
    expect_rel(u.y(), load * l * l * l / (3 * ei), 1e-6);
    expect_rel(t.z(), load * l * l / (2 * ei), 1e-6);
    // forces and moments at the closed-form displacement
    const auto [f, m] =
        p.load_on_end(Vec3(0, load * l * l * l / (3 * ei), 0), Vec3(0, 0, load * l * l / (2 * ei)));
    expect_rel(f.y(), -load, 1e-6);
    EXPECT_NEAR(m.norm(), 0.0, 1e-6 * load * l);
}

TEST(BeamClosedForm, CantileverTipMoment) {
    Pair p;
    const double moment = 1e-12; // N m: end rotation ~ 6e-7
    const double ei = kE * p.inertia(), l = p.length();
    const auto [u, t] = p.solve(Vec3::Zero(), Vec3(0, 0, moment));
    expect_rel(u.y(), moment * l * l / (2 * ei), 1e-6);
    expect_rel(t.z(), moment * l / ei, 1e-6);
    EXPECT_NEAR(u.x(), 0.0, 1e-6 * std::abs(u.y()));
}

TEST(BeamClosedForm, Torsion) {
    Pair p;
    const double torque = 1e-12;
    const double gj = p.shear_modulus() * 2 * p.inertia(), l = p.length();
    const auto [u, t] = p.solve(Vec3::Zero(), Vec3(torque, 0, 0));
    expect_rel(t.x(), torque * l / gj, 1e-6);
    EXPECT_NEAR(t.tail<2>().norm(), 0.0, 1e-6 * std::abs(t.x()));
    const auto [f, m] = p.load_on_end(Vec3::Zero(), Vec3(torque * l / gj, 0, 0));
    expect_rel(m.x(), -torque, 1e-6);
}

TEST(BeamClosedForm, VonMisesStress) {
    Pair p;
    CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
    const double strain = 2e-4;
    p.s.x[1] = Vec3((1 + strain) * p.length(), 0, 0);
    beams.add_forces(p.s);
    beams.update_stress(p.s);
    expect_rel(beams.normal_stress()[0], kE * strain, 1e-9);
    expect_rel(beams.von_mises()[0], kE * strain, 1e-9);
    // A strength counts from the next force evaluation on.
    beams.set_strength(0, 0.5 * kE * strain);
    EXPECT_TRUE(beams.apply_failure(0.5e-6).empty());
    beams.add_forces(p.s);
    EXPECT_EQ(beams.apply_failure(1e-6), std::vector<Index>{0});
    EXPECT_EQ(beams.broken()[0], 1);
    EXPECT_DOUBLE_EQ(beams.break_time()[0], 1e-6);
    beams.add_forces(p.s);
    EXPECT_TRUE(beams.apply_failure(2e-6).empty()); // stays broken, counted once
    beams.update_stress(p.s);
    EXPECT_EQ(beams.von_mises()[0], 0.0); // a broken beam carries nothing
}

// Just under its strength a beam holds; just over, it breaks.
TEST(BeamClosedForm, BreaksOnlyAboveItsStrength) {
    Pair p;
    CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
    p.s.x[1] = Vec3((1 + 2e-4) * p.length(), 0, 0);
    beams.add_forces(p.s);
    beams.update_stress(p.s);
    const double vm = beams.von_mises()[0];
    beams.set_strength(0, vm * (1 + 1e-12));
    beams.add_forces(p.s);
    EXPECT_TRUE(beams.apply_failure(1e-6).empty());
    beams.set_strength(0, vm * (1 - 1e-12));
    beams.add_forces(p.s);
    EXPECT_EQ(beams.apply_failure(2e-6), std::vector<Index>{0});
}

// Coulomb-Mohr with m = 10: a beam in tension breaks at its strength, one in
// compression only at ten times it (von Mises breaks both at the strength), one in
// torsion at sigma_t / (1 + 1/m); one under a pure moment reads its tensile fibre.
TEST(BeamClosedForm, CoulombMohrTellsTensionFromCompression) {
    const double m = 10.0, strain = 2e-4, s0 = kE * strain;
    auto breaks = [](Pair& p, CohesiveBeams& beams, double strength) {
        beams.set_strength(0, strength);
        beams.add_forces(p.s);
        return !beams.apply_failure(1e-6).empty();
    };
    for (const double sign : {1.0, -1.0}) {
        Pair p;
        CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
        beams.set_failure_criterion(FailureCriterion::CoulombMohr, m);
        p.s.x[1] = Vec3((1 + sign * strain) * p.length(), 0, 0);
        beams.update_stress(p.s);
        const double expected = sign > 0 ? s0 : s0 / m;
        expect_rel(beams.equivalent_stress()[0], expected, 1e-9);
        EXPECT_FALSE(breaks(p, beams, expected * (1 + 1e-9))) << "sign " << sign;
        EXPECT_TRUE(breaks(p, beams, expected * (1 - 1e-9))) << "sign " << sign;
        CohesiveBeams vm(p.store, p.elements, {kRatio, kE, kNu});
        EXPECT_TRUE(breaks(p, vm, 0.5 * s0)) << "von Mises, sign " << sign;
    }
    {
        Pair p;
        CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
        beams.set_failure_criterion(FailureCriterion::CoulombMohr, m);
        const double angle = 1e-4;
        p.s.q[1] = Quat(Eigen::AngleAxisd(angle, Vec3::UnitX()));
        beams.update_stress(p.s);
        const double tau = beams.shear_stress()[0];
        ASSERT_GT(tau, 0.0);
        expect_rel(tau, p.shear_modulus() * angle / p.length() * p.rb(), 1e-6);
        expect_rel(beams.equivalent_stress()[0], tau * (1 + 1 / m), 1e-9);
    }
    {
        Pair p;
        CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
        beams.set_failure_criterion(FailureCriterion::CoulombMohr, m);
        p.s.q[1] = Quat(Eigen::AngleAxisd(1e-4, Vec3::UnitZ()));
        beams.update_stress(p.s);
        // No axial force: the tensile fibre carries +|M| r / I, the worse of the two.
        expect_rel(beams.equivalent_stress()[0], beams.normal_stress()[0], 1e-9);
    }
    Pair p;
    CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
    EXPECT_THROW(beams.set_failure_criterion(FailureCriterion::CoulombMohr, 0.5),
                 std::invalid_argument);
}

// The element-stress criterion on one beam between two elements of volume V: each
// element's virial is N L n n^T / 2 V (N the axial force), so is their neighbourhood's
// and the beam's; in tension it breaks at sigma_1 = N L / 2 V = its strength, in
// compression only at m times that.
TEST(BeamClosedForm, ElementStressTellsTensionFromCompression) {
    const double m = 8.0, strain = 2e-4, volume = 3e-17;
    for (const double sign : {1.0, -1.0}) {
        Pair p;
        CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
        EXPECT_THROW(beams.set_failure_criterion(FailureCriterion::ElementStress, m),
                     std::invalid_argument)
            << "needs the volumes";
        EXPECT_THROW(beams.set_element_stress_criterion(m, {volume}), std::invalid_argument);
        beams.set_element_stress_criterion(m, {volume, volume});
        p.s.x[1] = Vec3((1 + sign * strain) * p.length(), 0, 0);
        const double n = kE * p.area() * strain; // |N|
        const double sigma = n * (1 + sign * strain) * p.length() / (2 * volume);
        auto breaks = [&](double strength) { return breaks_at(beams, p, strength); };
        const double expected = sign > 0 ? sigma : sigma / m;
        EXPECT_FALSE(breaks(expected * (1 + 1e-9))) << "sign " << sign;
        beams.update_stress(p.s);
        expect_rel(beams.equivalent_stress()[0], expected, 1e-9);
        for (const auto& t : beams.element_stress()) {
            expect_rel(t[0], sign * sigma, 1e-12);
            for (size_t c = 1; c < 6; ++c)
                EXPECT_NEAR(t[c], 0.0, 1e-9 * sigma) << "component " << c;
        }
        EXPECT_TRUE(breaks(expected * (1 - 1e-9))) << "sign " << sign;
    }
}

// micro.stress_rings: a chain 0 - 1 - 2 of equal volumes, only beam 0-1 stretched (its
// virial sigma at elements 0 and 1, none at 2). One ring averages each element over
// itself and its bonded neighbours: 1, 2/3, 1/2 of sigma; two rings average those
// again: 5/6, 13/18, 7/12. A beam reads the mean of its ends.
TEST(BeamClosedForm, ElementStressRingsAverageTheNeighboursNeighbours) {
    const double volume = 3e-17, strain = 2e-4;
    core::ElementStore elements;
    elements.radius = {kR, kR, kR};
    elements.position = {Vec3::Zero(), Vec3(2 * kR, 0, 0), Vec3(4 * kR, 0, 0)};
    core::BeamStore store;
    store.i = {0, 1};
    store.j = {1, 2};
    store.length0 = {2 * kR, 2 * kR};
    ElementState s = ElementState::at_rest(elements, 1e13);
    s.x[0] = Vec3(-strain * 2 * kR, 0, 0);
    const double rb = kRatio * kR, n = kE * kPi * rb * rb * strain;
    const double sigma = n * (1 + strain) * 2 * kR / (2 * volume);
    const std::vector<std::array<double, 2>> want = {
        {(1 + 2.0 / 3) / 2, (2.0 / 3 + 0.5) / 2},
        {(5.0 / 6 + 13.0 / 18) / 2, (13.0 / 18 + 7.0 / 12) / 2}};
    for (int rings = 1; rings <= 2; ++rings) {
        CohesiveBeams beams(store, elements, {kRatio, kE, kNu});
        beams.set_element_stress_criterion(8.0, {volume, volume, volume}, rings);
        beams.add_forces(s); // the loads the stresses are taken from
        beams.update_stress(s);
        for (size_t k = 0; k < 2; ++k)
            expect_rel(beams.equivalent_stress()[k], want[rings - 1][k] * sigma, 1e-9);
    }
    CohesiveBeams beams(store, elements, {kRatio, kE, kNu});
    EXPECT_THROW(beams.set_element_stress_criterion(8.0, {volume, volume, volume}, 0),
                 std::invalid_argument);
}

// Effect ductile_transition's ratio per beam: a compressed pair breaks at m times its
// tensile strength for the beam's own m (8: brittle; 1: ductile, alike), and the
// elements' screening, bounded with each element's beams' smallest m, lets no break
// through unseen.
TEST(BeamClosedForm, ElementStressRatioPerBeamTellsBrittleFromDuctile) {
    const double strain = 2e-4, volume = 3e-17;
    Pair p;
    p.s.x[1] = Vec3((1 - strain) * p.length(), 0, 0);
    const double sigma = kE * p.area() * strain * (1 - strain) * p.length() / (2 * volume);
    for (const double m : {8.0, 1.0}) {
        CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
        beams.set_element_stress_criterion(20.0, {volume, volume});
        beams.set_ratio_per_beam();
        beams.set_compressive_ratio(0, m);
        auto breaks = [&](double strength) { return breaks_at(beams, p, strength); };
        EXPECT_FALSE(breaks(sigma / m * (1 + 1e-9))) << "m " << m;
        EXPECT_TRUE(breaks(sigma / m * (1 - 1e-9))) << "m " << m;
    }
    CohesiveBeams von_mises(p.store, p.elements, {kRatio, kE, kNu});
    EXPECT_THROW(von_mises.set_ratio_per_beam(), std::invalid_argument);
}

TEST(BeamClosedForm, ObjectiveUnderLargeRigidRotation) {
    Pair p;
    const Vec3 u(1e-10, 2e-10, -1e-10), theta(1e-5, -2e-5, 3e-5);
    const auto [f0, m0] = p.load_on_end(u, theta);
    // The same deformed pair, turned by 90 degrees about an oblique axis.
    const Quat r(Eigen::AngleAxisd(kPi / 2, Vec3(1, 1, 0).normalized()));
    CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
    ElementState s = p.s;
    s.x[0] = r * Vec3::Zero();
    s.x[1] = r * (p.elements.position[1] + u);
    s.q[0] = r;
    s.q[1] = r * Quat(Eigen::AngleAxisd(theta.norm(), theta.normalized()));
    for (auto& f : s.f)
        f.setZero();
    for (auto& t : s.torque)
        t.setZero();
    beams.add_forces(s);
    EXPECT_LT((s.f[1] - r * f0).norm(), 1e-9 * f0.norm());
    EXPECT_LT((s.torque[1] - r * m0).norm(), 1e-9 * m0.norm());
    // A rigid rotation alone gives no force at all.
    ElementState rigid = p.s;
    rigid.x[1] = r * p.elements.position[1];
    rigid.q = {r, r};
    for (auto& f : rigid.f)
        f.setZero();
    for (auto& t : rigid.torque)
        t.setZero();
    beams.add_forces(rigid);
    EXPECT_LT(rigid.f[1].norm(), 1e-9 * f0.norm());
    EXPECT_LT(rigid.torque[1].norm(), 1e-9 * m0.norm());
}

// The four-at-a-time kernel (AVX2 where built) computes what the one-at-a-time
// kernel computes, bit for bit: on a packed body with every element moved and
// turned at random, some beams broken (so groups take both paths) and strengths
// spread around the stresses (so the failure check takes both branches).
static void four_at_a_time_matches_one_at_a_time(FailureCriterion criterion) {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Sphere;
    p.shape.radius = 30e-6;
    p.target_count = 800;
    const core::Body body = core::pack(p);
    ElementState s = ElementState::at_rest(body.elements, 1e13);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Index i = 0; i < s.size(); ++i) {
        s.x[i] += 2e-8 * Vec3(u(rng), u(rng), u(rng));
        s.q[i] = Quat(Eigen::AngleAxisd(0.01 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
    }
    CohesiveBeams four(body.beams, body.elements, {kRatio, kE, kNu});
    CohesiveBeams one(body.beams, body.elements, {kRatio, kE, kNu});
    one.set_one_at_a_time(true);
    four.set_failure_criterion(criterion, 8.0);
    one.set_failure_criterion(criterion, 8.0);
    ASSERT_GT(four.size(), 1000);
    // Strengths from the stresses of this state: about half the beams are over.
    four.update_stress(s);
    std::vector<double> vm = four.equivalent_stress();
    std::vector<double> sorted = vm;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (Index k = 0; k < four.size(); ++k) {
        const double strength = k % 5 == 0 ? kInf : median * (1.0 + 0.5 * u(rng));
        four.set_strength(k, strength);
        one.set_strength(k, strength);
    }
    for (int round = 0; round < 2; ++round) {
        ElementState s4 = s, s1 = s;
        four.add_forces(s4);
        one.add_forces(s1);
        for (Index k = 0; k < four.size(); ++k) {
            ASSERT_EQ(four.load_on_second(k), one.load_on_second(k)) << "beam " << k;
            ASSERT_EQ(four.moment_on_first(k), one.moment_on_first(k)) << "beam " << k;
            ASSERT_EQ(four.moment_on_second(k), one.moment_on_second(k)) << "beam " << k;
        }
        EXPECT_EQ(s4.f, s1.f);
        EXPECT_EQ(s4.torque, s1.torque);
        const std::vector<Index> broke4 = four.apply_failure(1e-6),
                                 broke1 = one.apply_failure(1e-6);
        EXPECT_EQ(broke4, broke1);
        if (round == 0) {
            EXPECT_GT(broke4.size(), 100u); // the second round has broken beams in many groups
            EXPECT_LT(broke4.size(), static_cast<size_t>(four.size()) * 3 / 4);
        }
    }
}

TEST(BeamClosedForm, FourAtATimeMatchesOneAtATimeBitForBit) {
    four_at_a_time_matches_one_at_a_time(FailureCriterion::VonMises);
}
TEST(BeamClosedForm, FourAtATimeMatchesOneAtATimeBitForBitCoulombMohr) {
    four_at_a_time_matches_one_at_a_time(FailureCriterion::CoulombMohr);
}
TEST(BeamClosedForm, FourAtATimeMatchesOneAtATimeBitForBitAxialCoulombMohr) {
    four_at_a_time_matches_one_at_a_time(FailureCriterion::AxialCoulombMohr);
}

// The axial Coulomb-Mohr criterion reads the section as a whole: tension at its
// strength, compression at m times it, and a beam bent by an end rotation only by
// its shear force, tau = |V| / A, never by its bending moment.
TEST(BeamClosedForm, AxialCoulombMohrLeavesBendingOut) {
    const double m = 10.0, strain = 2e-4, s0 = kE * strain;
    for (const double sign : {1.0, -1.0}) {
        Pair p;
        CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
        beams.set_failure_criterion(FailureCriterion::AxialCoulombMohr, m);
        p.s.x[1] = Vec3((1 + sign * strain) * p.length(), 0, 0);
        beams.update_stress(p.s);
        expect_rel(beams.equivalent_stress()[0], sign > 0 ? s0 : s0 / m, 1e-9);
    }
    Pair p;
    CohesiveBeams beams(p.store, p.elements, {kRatio, kE, kNu});
    beams.set_failure_criterion(FailureCriterion::AxialCoulombMohr, m);
    p.s.q[1] = Quat(Eigen::AngleAxisd(1e-4, Vec3::UnitZ()));
    beams.add_forces(p.s);
    beams.update_stress(p.s);
    const Vec3 f = beams.load_on_second(0);
    const double shear = Vec3(0.0, f.y(), f.z()).norm(); // the beam lies along x
    ASSERT_GT(shear, 0.0);
    expect_rel(beams.equivalent_stress()[0], shear / p.area() * (1 + 1 / m), 1e-9);
    EXPECT_LT(beams.equivalent_stress()[0], 0.5 * beams.normal_stress()[0]); // bending left out
}
