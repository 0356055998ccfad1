// Heat conduction in the DEM against closed forms (MODEL.md section 5): a steady
// bar, a semi-infinite body under constant flux, energy of an insulated body, and
// lumped cooling by convection.
#include "conduction_bars.hpp"
#include "core/packing.hpp"
#include "thermal/conduction_calibration.hpp"
#include "thermal/cvode_solver.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

using namespace abrade;
using namespace abrade::thermal;

namespace {
constexpr double kT0 = test::kRoomTemperature;

core::Body box(double x, double y, double z, double r = 3e-6) {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Box;
    p.shape.size = Vec3(x, y, z);
    p.radius_mean = r;
    return core::pack(p);
}

using test::constant_alumina;

// A small bar (42 x 42 x 120 um, ~1,100 elements): the calibration itself runs on
// bulk bars (test_thermal_calibration.cpp).
core::Body small_bar(std::uint64_t seed) {
    return test::conduction_bar(Vec3(42e-6, 42e-6, 120e-6), seed);
}

const double kPublishedRatio = test::published_thermal_radius();
double calibrated_ratio() {
    return kPublishedRatio;
}
} // namespace

// The sanitizer build runs this one; the 2 % flux check runs on bulk bars in
// verification_heat_bars (too slow under ASan). Bars this small read a few per cent
// high (README), so the flux is checked here against gross errors only.
TEST(HeatClosedForm, SteadyBarLinearProfile) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        const ConductionResult r =
            virtual_conduction_test(small_bar(seed), constant_alumina(), kPublishedRatio);
        std::printf("42 x 42 x 120 um bar, seed %d: K %.2f W/mK (%+.1f %%), profile deviation "
                    "%.2f %% of the span\n",
                    static_cast<int>(seed), r.conductivity, 100 * (r.conductivity - 37) / 37,
                    100 * r.profile_deviation);
        EXPECT_LT(r.profile_deviation, 0.02);
        EXPECT_NEAR(r.conductivity, 37.0, 0.1 * 37.0);
    }
}

// The conduction test's steady solve (Newton on dT/dt = 0) against the limit of the
// transient it replaced: CVODE run six of the slowest diffusion times, where the slowest
// mode has decayed by e^-59. A conductivity falling to 40 % over the span (a table, so
// Newton iterates) and a capacity rising: every element within 1e-6 of the span.
TEST(HeatClosedForm, SteadySolveIsTheTransientsLimit) {
    const core::Body b = small_bar(1);
    Material m;
    m.conductivity = PropertyTable({kT0, kT0 + 100}, {37.0, 15.0});
    m.heat_capacity = PropertyTable({kT0, kT0 + 100}, {780.0, 900.0});
    ThermalNetwork net(b, m, kPublishedRatio);
    const auto bottom = exposed_area(b, {"bottom"}), top = exposed_area(b, {"top"});
    std::vector<double> t0(b.elements.size(), kT0 + 50);
    std::vector<Index> held;
    for (Index i = 0; i < b.elements.size(); ++i)
        if (bottom[i] > 0 || top[i] > 0) {
            t0[i] = bottom[i] > 0 ? kT0 + 100 : kT0;
            held.push_back(i);
        }
    net.set_fixed(held);
    const std::vector<double> steady = steady_state(net, t0, held, 100.0);
    const double slowest = 15.0 / (m.density * 900.0), h = b.shape.size.z();
    CvodeSolver cv(net, t0, 0.0, {1e-9, 1e-9, 1000000});
    cv.advance(6.0 * h * h / slowest);
    double worst = 0.0, spread = 0.0;
    for (Index i = 0; i < b.elements.size(); ++i) {
        worst = std::max(worst, std::abs(steady[i] - cv.temperatures()[i]));
        spread = std::max(spread, std::abs(steady[i] - t0[i]));
    }
    std::printf("steady solve against CVODE at six diffusion times: largest difference %.2e K "
                "(the field moved up to %.1f K)\n",
                worst, spread);
    EXPECT_LT(worst, 1e-6 * 100.0);
    EXPECT_GT(spread, 10.0); // it solved something
}

TEST(HeatClosedForm, SemiInfiniteBodyUnderConstantFlux) {
    const double height = 180e-6, q = 2e8, t_end = 6e-5;
    const core::Body b = box(42e-6, 42e-6, height);
    const Material m = constant_alumina();
    ThermalNetwork net(b, m, calibrated_ratio());
    net.set_flux(q, exposed_area(b, {"top"}));
    CvodeSolver cv(net, std::vector<double>(b.elements.size(), kT0), 0.0, {1e-7, 1e-6, 500000});
    cv.advance(t_end);
    const double alpha = 37.0 / (3900.0 * 780.0);
    // Surface temperature from the top layers, extrapolated to z = height by a
    // quadratic fit of T(depth) over the elements in the top 12 um.
    Eigen::MatrixXd a(0, 3);
    Eigen::VectorXd rhs(0);
    double worst_depth_error = 0.0;
    for (Index i = 0; i < b.elements.size(); ++i) {
        if (!net.connected(i)) continue; // rattlers of the packing hold no beam
        const double depth = height - b.elements.position[i].z();
        const double x = depth / (2 * std::sqrt(alpha * t_end));
        const double exact = 2 * q * std::sqrt(alpha * t_end) / 37.0 *
                             (std::exp(-x * x) / std::sqrt(kPi) - x * std::erfc(x));
        if (depth < 60e-6)
            worst_depth_error =
                std::max(worst_depth_error, std::abs(cv.temperatures()[i] - kT0 - exact) / exact);
        if (depth < 12e-6) {
            a.conservativeResize(a.rows() + 1, 3);
            rhs.conservativeResize(rhs.size() + 1);
            a.row(a.rows() - 1) << 1.0, depth, depth * depth;
            rhs[rhs.size() - 1] = cv.temperatures()[i] - kT0;
        }
    }
    const Eigen::Vector3d fit = a.colPivHouseholderQr().solve(rhs);
    const double want = 2 * q * std::sqrt(t_end / (kPi * 37.0 * 3900.0 * 780.0));
    std::printf("surface rise %.2f K, closed form %.2f K (%+.2f %%); worst element error "
                "against the depth solution (top 60 um): %.2f %%\n",
                fit[0], want, 100 * (fit[0] - want) / want, 100 * worst_depth_error);
    EXPECT_NEAR(fit[0], want, 0.05 * want);
    // The far side must not have warmed yet (semi-infinite).
    double bottom = 0;
    for (Index i = 0; i < b.elements.size(); ++i)
        if (b.elements.position[i].z() < 10e-6)
            bottom = std::max(bottom, cv.temperatures()[i] - kT0);
    EXPECT_LT(bottom, 0.01 * want);
}

TEST(HeatClosedForm, InsulatedBodyKeepsEnergy) {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::HalfSphere;
    p.shape.radius = 30e-6;
    p.radius_mean = 3e-6;
    const core::Body b = core::pack(p);
    const auto heated = exposed_area(b, {"sphere"});
    for (const bool variable : {false, true}) {
        const Material m = variable ? Material{} : constant_alumina();
        ThermalNetwork net(b, m, calibrated_ratio());
        const double q = 3e8;
        net.set_flux(q, heated);
        std::vector<double> t0(b.elements.size(), kT0);
        CvodeSolver cv(net, t0, 0.0, {1e-9, 1e-7, 500000});
        const double t_end = 2e-4;
        cv.advance(t_end);
        double power = 0;
        for (const double a : heated)
            power += q * a;
        const double stored = net.enthalpy(cv.temperatures().data(), kT0);
        const double rel = std::abs(stored - power * t_end) / (power * t_end);
        std::printf("%s properties: energy in %.6g J, stored %.6g J, relative error %.2g\n",
                    variable ? "temperature-dependent" : "constant", power * t_end, stored, rel);
        EXPECT_LT(rel, variable ? 1e-4 : 1e-6);
    }
}

TEST(HeatClosedForm, LumpedCoolingByConvection) {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Sphere;
    p.shape.radius = 15e-6;
    p.radius_mean = 3e-6;
    const core::Body b = core::pack(p);
    const double h = 1e5, hot = 600.0, ambient = kT0; // Biot h R / K = 0.04
    ThermalNetwork net(b, constant_alumina(), calibrated_ratio());
    net.set_convection(h, ambient, exposed_area(b, {"sphere"}));
    CvodeSolver cv(net, std::vector<double>(b.elements.size(), hot), 0.0, {1e-7, 1e-6, 500000});
    const double tau = 3900.0 * 780.0 * p.shape.radius / (3.0 * h);
    for (const double t : {0.5 * tau, tau, 2 * tau}) {
        cv.advance(t);
        double mean = 0, vol = 0;
        for (Index i = 0; i < b.elements.size(); ++i) {
            mean += net.volume()[i] * cv.temperatures()[i];
            vol += net.volume()[i];
        }
        mean /= vol;
        const double want = ambient + (hot - ambient) * std::exp(-t / tau);
        std::printf("t = %.2f tau: mean excess %.3f K, exponential %.3f K\n", t / tau,
                    mean - ambient, want - ambient);
        EXPECT_NEAR(mean - ambient, want - ambient, 0.02 * (want - ambient));
    }
}

// Contact conduction (effect contact_conduction): two elements with no beam, in
// contact over a radius a, exchange heat through G = 2 K a; the difference of their
// temperatures decays as exp(-G (1/C_0 + 1/C_1) t) and their heat is kept.
TEST(HeatClosedForm, ContactConductanceBetweenTwoElements) {
    const double r = 3e-6, a = 0.5e-6;
    core::Body b;
    b.shape.kind = core::ShapeKind::Box;
    b.shape.size = Vec3(4 * r, 2 * r, 2 * r);
    b.elements.radius = {r, r};
    b.elements.position = {Vec3(r, r, r), Vec3(2.9 * r, r, r)};
    ThermalNetwork net(b, constant_alumina(), calibrated_ratio());
    EXPECT_FALSE(net.connected(0));
    net.set_contacts({{0, 1, a}});
    EXPECT_TRUE(net.connected(0));
    EXPECT_EQ(net.contacts(), 1);
    const double c0 = net.capacity(0, kT0), c1 = net.capacity(1, kT0);
    const double g = 2.0 * 37.0 * a, rate = g * (1.0 / c0 + 1.0 / c1);
    CvodeSolver cv(net, {kT0 + 100.0, kT0}, 0.0, {1e-9, 1e-9, 500000});
    for (const double t : {0.5 / rate, 1.0 / rate, 3.0 / rate}) {
        cv.advance(t);
        const auto& temp = cv.temperatures();
        EXPECT_NEAR(temp[0] - temp[1], 100.0 * std::exp(-rate * t), 1e-4 * 100.0);
        EXPECT_NEAR(c0 * temp[0] + c1 * temp[1], c0 * (kT0 + 100.0) + c1 * kT0, 1e-9 * c0 * kT0);
    }
    net.set_contacts({});
    EXPECT_EQ(net.contacts(), 0);
    EXPECT_FALSE(net.connected(1));
}
