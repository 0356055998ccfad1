#include "mechanics/load_shares.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using abrade::Vec3;
using abrade::mechanics::boussinesq_shares;

namespace {
// A square grid of equal elements on the plane z = h, out to radius l.
struct Plane {
    std::vector<Vec3> centre;
    std::vector<double> radius;
};
Plane grid(double h, double l, double pitch) {
    Plane p;
    const int n = static_cast<int>(l / pitch);
    for (int a = -n; a <= n; ++a)
        for (int b = -n; b <= n; ++b) {
            const double x = (a + 0.5) * pitch, y = (b + 0.5) * pitch;
            if (x * x + y * y > l * l) continue;
            p.centre.emplace_back(x, y, h);
            p.radius.push_back(0.5 * pitch);
        }
    return p;
}
} // namespace

TEST(LoadShares, BoussinesqSharesSumToOneAndFollowTheTraction) {
    const std::vector<Vec3> c = {{0, 0, 40e-6}, {30e-6, 0, 40e-6}, {0, -60e-6, 45e-6}};
    const std::vector<double> r = {3e-6, 2e-6, 2.5e-6};
    const Vec3 point(1e-6, 0, 0);
    const auto w = boussinesq_shares(c, r, point);
    ASSERT_EQ(w.size(), 3u);
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-15);
    const auto traction = [&](size_t k) {
        const Vec3 d = c[k] - point;
        return r[k] * r[k] * std::pow(d.z(), 3) / std::pow(d.norm(), 5);
    };
    EXPECT_NEAR(w[1] / w[0], traction(1) / traction(0), 1e-12 * traction(1) / traction(0));
    EXPECT_NEAR(w[2] / w[0], traction(2) / traction(0), 1e-12 * traction(2) / traction(0));
}

// On a plane at depth h, Boussinesq's traction within radius a carries
// 1 - (h / sqrt(a^2 + h^2))^3 of the point force: the shares of a fine grid out to
// l, within a, carry that over its value at l.
TEST(LoadShares, BoussinesqSharesCarryTheHalfSpacesResultantWithinEachRadius) {
    const double h = 42e-6, l = 106e-6;
    const Plane p = grid(h, l, 0.5e-6);
    const auto w = boussinesq_shares(p.centre, p.radius, Vec3::Zero());
    const auto carried = [h](double a) { return 1.0 - std::pow(h / std::hypot(a, h), 3); };
    for (const double a : {10e-6, 30e-6, 60e-6}) {
        double within = 0.0;
        for (size_t k = 0; k < w.size(); ++k)
            if (std::hypot(p.centre[k].x(), p.centre[k].y()) < a) within += w[k];
        EXPECT_NEAR(within, carried(a) / carried(l), 2e-3) << "a = " << a;
    }
}

TEST(LoadShares, AnElementAtThePointsDepthIsRefused) {
    EXPECT_THROW(boussinesq_shares({{1e-6, 0, 0}}, {1e-6}, Vec3::Zero()), std::invalid_argument);
}
