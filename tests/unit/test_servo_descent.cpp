// The servo that holds a loaded grain's descent (effect servo_descent): its law in
// closed form, on a few elements with forces set by hand.
#include "mechanics/integrator.hpp"
#include "mechanics/servo_descent.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace abrade;
using namespace abrade::mechanics;

namespace {
ElementState four_elements() {
    ElementState s;
    for (int i = 0; i < 4; ++i) {
        s.x.push_back(Vec3(1e-5 * i, 0, 1e-5));
        s.v.push_back(Vec3(0.01 * i, 0, 0.02 * (i - 1))); // motion about the mean
        s.q.push_back(Quat::Identity());
        s.w.push_back(Vec3::Zero());
        s.f.push_back(Vec3::Zero());
        s.torque.push_back(Vec3::Zero());
        s.mass.push_back(1e-6 * (1 + i));
        s.inertia.push_back(1e-18);
        s.fixed.push_back(0);
    }
    return s;
}
double mean_z(const ElementState& s, const std::vector<Index>& members) {
    double p = 0, m = 0;
    for (const Index i : members) {
        p += s.mass[i] * s.v[i].z();
        m += s.mass[i];
    }
    return p / m;
}
} // namespace

// Nothing holds the grain: over its response time it comes to the stated speed,
// whatever its mass, and its motion about its mean is the scaled masses' own.
TEST(ServoDescent, AGrainNothingHoldsComesDownAtTheStatedSpeed) {
    ElementState s = four_elements();
    const double load = 2.0, speed = 0.5, dt = 1e-8, tau = 1e-7;
    ServoDescent servo(2, load, speed, tau, {});
    for (Index i = 0; i < 4; ++i)
        s.f[i] = Vec3(0, 0, -load / 4);
    const Vec3 relative = s.v[3] - s.v[0];
    servo.update_members(s, {});
    servo.note_forces(s);
    servo.after_kick(s, dt, 0.0);
    // A first-order follower: V' = (tau V + dt F / c) / (tau + dt), from rest.
    EXPECT_DOUBLE_EQ(servo.velocity(), -speed * dt / (tau + dt));
    EXPECT_NEAR(mean_z(s, {0, 1, 2, 3}), servo.velocity(), 1e-15);
    EXPECT_NEAR((s.v[3] - s.v[0] - relative).norm(), 0.0, 1e-15);
    for (int k = 0; k < 400; ++k)
        servo.after_kick(s, dt, 0.0);
    EXPECT_NEAR(servo.velocity(), -speed, 1e-12 * speed); // 40 tau on: e^-40 of the way left
    EXPECT_DOUBLE_EQ(servo.mass(), load / speed * tau);
}

// On stiff contacts the descent is critically damped: c = 4 K tau when that is
// above F / v_max, so its mass c tau and c give c / 2 sqrt(K c tau) = 1.
TEST(ServoDescent, StiffContactsDampTheDescentCritically) {
    ElementState s = four_elements();
    const double load = 2.0, speed = 0.5, dt = 1e-8, tau = 1e-7, k = 1e9;
    ServoDescent servo(2, load, speed, tau, {});
    s.f[0] = Vec3(0, 0, -0.3);
    servo.update_members(s, {});
    servo.note_forces(s);
    servo.after_kick(s, dt, k);
    const double c = 4 * k * tau; // 400 N s/m, above load / speed = 4
    const double drift = dt * -0.3 * k / (8 * c * c);
    EXPECT_DOUBLE_EQ(servo.drift(), drift);
    EXPECT_DOUBLE_EQ(servo.velocity(), (dt * (-0.3 / c + drift)) / (tau + dt));
    EXPECT_DOUBLE_EQ(servo.mass(), c * tau);
    EXPECT_NEAR(c / (2 * std::sqrt(k * servo.mass())), 1.0, 1e-12);
}

// The half kick to come is taken out beforehand, so the grain drifts at the servo's
// velocity; third-body, rattler and held elements are not carried.
TEST(ServoDescent, TheGrainDriftsAtTheServosVelocityAndCarriesOnlyItself) {
    ElementState s = four_elements();
    const double load = 1.0, speed = 1.0, dt = 1e-6;
    s.fixed[1] = FixZ;
    const std::vector<unsigned char> third{0, 0, 1, 0}, bonded{1, 1, 1, 0};
    ServoDescent servo(2, load, speed, dt, bonded);
    for (Index i = 0; i < 4; ++i)
        s.f[i] = Vec3(0, 0, -0.1 * (i + 1));
    servo.update_members(s, third);
    servo.note_forces(s);
    const Vec3 v1 = s.v[1], v2 = s.v[2], v3 = s.v[3];
    servo.after_kick(s, dt, 0.0);
    // Only element 0 is the grain: F = -0.1 N, c = 1 N s/m, tau = dt.
    EXPECT_DOUBLE_EQ(servo.velocity(), -0.05);
    EXPECT_EQ(s.v[1], v1);
    EXPECT_EQ(s.v[2], v2);
    EXPECT_EQ(s.v[3], v3);
    servo.before_kick(s, dt);
    Integrator verlet(s, IntegratorSettings{dt, 0.0});
    verlet.kick_drift(s);
    EXPECT_NEAR(s.v[0].z(), servo.velocity(), 1e-15);
}

// A grain on contacts of stiffness K whose surface wears away at a steady pace: the
// integral term takes the descent to that pace with the whole load on the contacts,
// where a dashpot alone would hold c V of it off them.
TEST(ServoDescent, AtASteadyWearPaceTheContactsCarryTheWholeLoad) {
    ElementState s = four_elements();
    const double load = 3.0, speed = 1.0, dt = 1e-8, tau = 1e-7, k = 1e8, pace = -0.03;
    ServoDescent servo(2, load, speed, tau, {});
    const double c = 4 * k * tau;                    // 40 N s/m: c V = 1.2 N, 40 % of the load
    double z = 0.0, surface = load / k, force = 0.0; // at rest on the contacts
    servo.update_members(s, {});
    for (int n = 0; n < 200000; ++n) { // 2 ms, 125 times T_i = 8 c / K
        force = k * std::max(surface - z, 0.0) - load;
        for (Index i = 0; i < 4; ++i)
            s.f[i] = Vec3(0, 0, force / 4);
        servo.note_forces(s);
        servo.after_kick(s, dt, k);
        z += dt * servo.velocity();
        surface += dt * pace;
    }
    EXPECT_NEAR(servo.velocity(), pace, 1e-9);
    EXPECT_NEAR(servo.drift(), pace, 1e-6);
    EXPECT_LT(std::abs(force), 1e-6 * c * std::abs(pace));
}
