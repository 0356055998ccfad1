// Workpiece planes of any orientation (mechanics/workpiece.hpp, contact_laws.hpp): an
// element overlapping a plane by delta is pushed along the plane's normal by
// kappa delta; friction acts along the plane's sliding direction with the plane's
// coefficient, not at all on a plane at rest; the plane's total normal force is
// what the kernel applied; two planes add.
#include "mechanics/wear_contacts.hpp"

#include <gtest/gtest.h>

using namespace abrade;
using namespace abrade::mechanics;

namespace {
constexpr double kR = 3e-6, kDelta = 1e-8;

ElementState one_element(const Vec3& x) {
    ElementState s;
    s.x = {x};
    s.v.assign(1, Vec3::Zero());
    s.q.assign(1, Quat::Identity());
    s.w.assign(1, Vec3::Zero());
    s.f.assign(1, Vec3::Zero());
    s.torque.assign(1, Vec3::Zero());
    s.mass = {1e-12};
    s.inertia = {0.4e-12 * kR * kR};
    s.fixed = {0};
    return s;
}

Workpiece tilted(double speed, double mu) {
    Workpiece w;
    w.point = Vec3(1e-6, -2e-6, 3e-6);
    w.normal = Vec3(1, 2, 2) / 3.0;
    w.sliding_direction = Vec3(2, -2, 1) / 3.0; // normal to it
    w.speed = speed;
    w.friction = mu;
    return w;
}

ContactLaws plane_laws(std::vector<Workpiece> planes, bool friction) {
    ContactLaws laws;
    laws.plane = PlaneContact{std::move(planes)};
    if (friction) laws.friction = TangentialFriction();
    return laws;
}
} // namespace

TEST(WorkpiecePlanes, TiltedPlanePushesAlongItsNormal) {
    const Workpiece w = tilted(0.0, 0.5);
    ElementState s = one_element(w.point + (kR - kDelta) * w.normal);
    WearContacts contacts({kR}, plane_laws({w}, true));
    contacts.add_forces(s, {0}, nullptr);
    const double k = ContactParams{}.stiffness;
    // At rest the plane is frictionless: the force is the spring alone.
    EXPECT_NEAR((s.f[0] - k * kDelta * w.normal).norm(), 0.0, 1e-9 * k * kDelta);
    EXPECT_NEAR(contacts.plane_normal_force()[0], k * kDelta, 1e-9 * k * kDelta);
    EXPECT_NEAR(contacts.plane_forces(s)[0], k * kDelta, 1e-9 * k * kDelta);
}

TEST(WorkpiecePlanes, SlidingPlaneDragsAlongItsDirectionWithItsFriction) {
    const Workpiece w = tilted(10.0, 0.5);
    ElementState s = one_element(w.point + (kR - kDelta) * w.normal);
    WearContacts contacts({kR}, plane_laws({w}, true));
    contacts.add_forces(s, {0}, nullptr);
    const double fn = ContactParams{}.stiffness * kDelta;
    EXPECT_NEAR(s.f[0].dot(w.normal), fn, 1e-9 * fn);
    EXPECT_NEAR(s.f[0].dot(w.sliding_direction), 0.5 * fn, 1e-9 * fn);
    // A third-body element has the third body's coefficient.
    ElementState t = one_element(s.x[0]);
    contacts.add_forces(t, {1}, nullptr);
    EXPECT_NEAR(t.f[0].dot(w.sliding_direction), ContactParams{}.friction_third * fn, 1e-9 * fn);
}

TEST(WorkpiecePlanes, TwoPlanesAdd) {
    Workpiece floor, wall;
    wall.point = Vec3(-kR + kDelta, 0, 0);
    wall.normal = Vec3(1, 0, 0);
    wall.sliding_direction = Vec3(0, 0, 1);
    ElementState s = one_element(Vec3(0, 0, kR - 2 * kDelta));
    WearContacts contacts({kR}, plane_laws({floor, wall}, false));
    contacts.add_forces(s, {0}, nullptr);
    const double k = ContactParams{}.stiffness;
    EXPECT_NEAR(s.f[0].x(), k * kDelta, 1e-9 * k * kDelta);
    EXPECT_NEAR(s.f[0].z(), 2 * k * kDelta, 1e-9 * k * kDelta);
    const auto each = contacts.plane_forces(s);
    ASSERT_EQ(each.size(), 2u);
    EXPECT_NEAR(each[0], 2 * k * kDelta, 1e-9 * k * kDelta);
    EXPECT_NEAR(each[1], k * kDelta, 1e-9 * k * kDelta);
    EXPECT_NEAR(contacts.plane_normal_force()[0], 3 * k * kDelta, 1e-9 * k * kDelta);
}

TEST(WorkpiecePlanes, ClearOfThePlaneNothing) {
    const Workpiece w = tilted(10.0, 0.5);
    ElementState s = one_element(w.point + (kR + kDelta) * w.normal);
    WearContacts contacts({kR}, plane_laws({w}, true));
    contacts.add_forces(s, {0}, nullptr);
    EXPECT_EQ(s.f[0], Vec3::Zero());
    EXPECT_EQ(contacts.plane_forces(s)[0], 0.0);
}
