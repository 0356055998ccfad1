// The assembled conduction Jacobian (for CVODE's KLU solver) against finite
// differences of the right-hand side, and the two linear solvers against each other
// on a body whose beams break and whose contacts change between intervals.
#include "tests/unit/small_cube.hpp"
#include "thermal/cvode_solver.hpp"
#include "thermal/thermal_network.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace abrade;
using namespace abrade::thermal;

namespace {
constexpr double kT0 = 293.15;

// Table 2's K(T); c_p constant, so that the Jacobian (coefficients frozen at T) is the
// exact derivative and finite differences can check every entry.
Material alumina_constant_cp() {
    Material m;
    m.heat_capacity = PropertyTable({kT0}, {780.0});
    return m;
}

std::vector<double> warm_field(const core::Body& b) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 700.0);
    std::vector<double> t(static_cast<size_t>(b.elements.size()));
    for (double& x : t)
        x = kT0 + u(rng);
    return t;
}
} // namespace

TEST(ThermalJacobian, MatchesFiniteDifferencesOfTheRhs) {
    const core::Body b = test::small_cube();
    ThermalNetwork net(b, alumina_constant_cp(), 0.9430);
    net.set_convection(1e4, kT0, exposed_area(b, {"top", "bottom"}));
    net.set_fixed({0});
    std::vector<unsigned char> broken(b.beams.i.size(), 0);
    for (size_t k = 0; k < broken.size(); k += 5)
        broken[k] = 1;
    net.set_broken(broken);
    // A contact across a broken beam (same pair as a pattern entry) and one elsewhere.
    net.set_contacts({{b.beams.i[0], b.beams.j[0], 0.4e-6}, {3, 40, 0.3e-6}});
    const std::vector<double> t = warm_field(b);
    std::vector<Index> rows, cols;
    std::vector<double> vals;
    net.jacobian(t.data(), rows, cols, vals);
    const auto n = static_cast<size_t>(b.elements.size());
    ASSERT_EQ(rows.size(), n + 1);
    ASSERT_EQ(static_cast<size_t>(rows.back()), vals.size());

    std::vector<double> r0(n), r1(n), tp = t;
    net.rhs(t.data(), r0.data());
    double worst = 0.0, scale = 0.0;
    for (const double v : vals)
        scale = std::max(scale, std::abs(v));
    for (size_t col = 0; col < n; col += 7) { // every seventh column: enough, and quick
        const double h = 1e-3;
        tp[col] = t[col] + h;
        net.rhs(tp.data(), r1.data());
        tp[col] = t[col];
        for (size_t row = 0; row < n; ++row) {
            double want = (r1[row] - r0[row]) / h, got = 0.0;
            for (Index p = rows[row]; p < rows[row + 1]; ++p)
                if (static_cast<size_t>(cols[p]) == col) got += vals[p];
            worst = std::max(worst, std::abs(got - want));
        }
    }
    // Finite differences with h = 1 mK on K(T) linear within a segment: exact to
    // rounding, except across a table point (a kink within h).
    EXPECT_LT(worst, 1e-5 * scale) << "largest entry " << scale;
    // Row 0 is fixed: an all-zero row.
    for (Index p = rows[0]; p < rows[1]; ++p)
        EXPECT_EQ(vals[p], 0.0);
}

TEST(ThermalJacobian, KluAndSpgmrAgreeAsBeamsBreakAndContactsChange) {
    const core::Body b = test::small_cube();
    std::vector<double> result[2];
    for (int solver = 0; solver < 2; ++solver) {
        ThermalNetwork net(b, Material{}, 0.9430); // Table 2, K and c_p follow T
        net.set_flux(2e8, exposed_area(b, {"top"}));
        net.set_convection(1e4, kT0, exposed_area(b, {"bottom"}));
        std::vector<unsigned char> broken(b.beams.i.size(), 0);
        net.set_broken(broken);
        CvodeSettings s{1e-8, 1e-6, 500000, solver == 0 ? LinearSolver::Spgmr : LinearSolver::Klu};
        CvodeSolver cv(net, std::vector<double>(static_cast<size_t>(b.elements.size()), kT0), 0.0,
                       s);
        cv.advance(2e-6);
        for (size_t k = 0; k < broken.size(); k += 4) // a quarter of the beams break
            broken[k] = 1;
        net.set_contacts({{b.beams.i[0], b.beams.j[0], 0.5e-6}, {5, 60, 0.5e-6}});
        cv.reinit();
        cv.advance(4e-6);
        net.set_contacts({{7, 90, 0.5e-6}}); // a new pattern: KLU analyses it again
        cv.reinit();
        cv.advance(8e-6);
        result[solver] = cv.temperatures();
    }
    double rise = 0.0, worst = 0.0;
    for (size_t i = 0; i < result[0].size(); ++i) {
        rise = std::max(rise, result[0][i] - kT0);
        worst = std::max(worst, std::abs(result[0][i] - result[1][i]));
    }
    std::printf("SPGMR against KLU after 8 us: largest difference %.2e K of a %.1f K rise\n", worst,
                rise);
    EXPECT_GT(rise, 10.0);
    EXPECT_LT(worst, 1e-5 * rise);
}
