// The explicit heat solver steps each element's enthalpy: the heat its books count
// is the heat the elements store, to round-off, though c_p follows the temperature
// and the steps are as long as stability allows.
#include "tests/unit/small_cube.hpp"
#include "thermal/explicit_solver.hpp"
#include "thermal/thermal_network.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace abrade;
using namespace abrade::thermal;

namespace {
constexpr double kT0 = 293.15;
} // namespace

// A cube heated on its top by 5e9 W/m2 and cooled by convection on its bottom, one
// element held at 20 C, c_p and K from Table 2 (c_p rises 57 % over the run's range):
// 40 coupling intervals of 0.5 us, each several steps at the stability limit. The
// enthalpy stored against the books (the heat in through the faces, less what the
// held element took) to 1e-10; a step in temperature (C(T) dT) misses by c_p' dT^2 / 2
// a step, which this heating makes 2e-3 of the heat.
TEST(ExplicitSolver, StoresTheHeatItsBooksCount) {
    const core::Body b = test::small_cube();
    ThermalNetwork net(b, Material{}, 0.9430);
    net.set_flux(5e9, exposed_area(b, {"top"}));
    net.set_convection(1e5, kT0, exposed_area(b, {"bottom"}));
    net.set_fixed({0});
    const std::vector<double> start(static_cast<size_t>(b.elements.size()), kT0);
    ExplicitSolver solver(net, start, 0.0);
    for (int k = 1; k <= 40; ++k)
        solver.advance(0.5e-6 * k);
    EXPECT_GT(solver.stats().steps, 80); // the limit, not the interval, sets the steps
    const std::vector<double>& t = solver.temperatures();
    double hottest = 0.0;
    for (const double x : t)
        hottest = std::max(hottest, x);
    EXPECT_GT(hottest, kT0 + 300.0); // through most of c_p's table
    EXPECT_DOUBLE_EQ(t[0], kT0);     // the held element
    const Books books = solver.books();
    const double stored = net.enthalpy(t.data(), kT0) - net.enthalpy(start.data(), kT0);
    ASSERT_GT(books[0], 0.0);
    EXPECT_GT(books[1], 0.0); // the held element took heat
    EXPECT_NEAR(stored, books[0] - books[1], 1e-10 * books[0]);
}
