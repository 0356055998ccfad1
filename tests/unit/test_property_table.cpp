#include "thermal/property_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

using abrade::thermal::PropertyTable;

static double kInf() {
    return std::numeric_limits<double>::infinity();
}

namespace {
// Alumina conductivity, Table 2 of the paper (20, 200, 650 C in K).
PropertyTable conductivity() {
    return {{293.15, 473.15, 923.15}, {37.0, 20.0, 9.0}};
}
} // namespace

TEST(PropertyTable, LinearBetweenPoints) {
    const PropertyTable k = conductivity();
    EXPECT_DOUBLE_EQ(k(293.15), 37.0);
    EXPECT_DOUBLE_EQ(k(473.15), 20.0);
    EXPECT_NEAR(k(383.15), 28.5, 1e-12); // half way, first segment
    EXPECT_NEAR(k(698.15), 14.5, 1e-12); // half way, second segment
    EXPECT_NEAR(k.slope(383.15), -17.0 / 180.0, 1e-15);
}

TEST(PropertyTable, HeldAtTheEndsOutside) {
    const PropertyTable k = conductivity();
    EXPECT_DOUBLE_EQ(k(200.0), 37.0);
    EXPECT_DOUBLE_EQ(k(2000.0), 9.0);
    EXPECT_FALSE(k.covers(2000.0));
    EXPECT_TRUE(k.covers(500.0));
    EXPECT_DOUBLE_EQ(k.slope(2000.0), 0.0);
}

TEST(PropertyTable, SinglePointIsConstant) {
    const PropertyTable rho({293.15}, {3900.0});
    EXPECT_DOUBLE_EQ(rho(1000.0), 3900.0);
}

TEST(PropertyTable, RefusesBadTables) {
    EXPECT_THROW(PropertyTable({300.0, 300.0}, {1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(PropertyTable({400.0, 300.0}, {1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(PropertyTable({300.0, 400.0}, {1.0}), std::invalid_argument);
    EXPECT_THROW(PropertyTable({}, {}), std::invalid_argument);
}

TEST(PropertyTable, InfiniteValuesStepAtAPoint) {
    // A strength table: unbreakable below 200 C, 1 GPa from 200 C on.
    const PropertyTable s({293.15, 473.05, 473.15, 923.15}, {kInf(), kInf(), 1e9, 1e9});
    EXPECT_TRUE(std::isinf(s(300.0)));
    EXPECT_TRUE(std::isinf(s(473.1)));
    EXPECT_DOUBLE_EQ(s(473.15), 1e9);
    EXPECT_DOUBLE_EQ(s(600.0), 1e9);
    EXPECT_THROW(PropertyTable({300.0}, {std::nan("")}), std::invalid_argument);
}

TEST(PropertyTable, AntiderivativeMatchesTheIntegral) {
    // Phi(T) = int_{T_0}^{T} K: the Kirchhoff transform of the conduction network.
    const PropertyTable k = conductivity();
    // An independent exact integral: the trapezoid rule on the pieces between the
    // table points inside (a, b), where the property is linear.
    const auto pieces = [&k](double a, double b) {
        const double sign = b < a ? -1.0 : 1.0;
        if (b < a) std::swap(a, b);
        std::vector<double> x{a};
        for (const double t : k.temperatures())
            if (t > a && t < b) x.push_back(t);
        x.push_back(b);
        double sum = 0.0;
        for (std::size_t i = 1; i < x.size(); ++i)
            sum += 0.5 * (k(x[i - 1]) + k(x[i])) * (x[i] - x[i - 1]);
        return sign * sum;
    };
    for (const double a : {200.0, 293.15, 350.0, 473.15, 600.0, 923.15, 1500.0})
        for (const double b : {250.0, 400.0, 700.0, 1200.0}) {
            EXPECT_NEAR(k.antiderivative(b) - k.antiderivative(a), pieces(a, b), 1e-9);
            EXPECT_DOUBLE_EQ(k.integral(a, b), k.antiderivative(b) - k.antiderivative(a));
        }
    // By hand: 20 C to 200 C is the trapezoid (37 + 20) / 2 * 180 = 5130; held 9 above.
    EXPECT_NEAR(k.antiderivative(473.15), 5130.0, 1e-9);
    EXPECT_NEAR(k.antiderivative(1023.15) - k.antiderivative(923.15), 900.0, 1e-9);
    EXPECT_NEAR(k.antiderivative(283.15), -370.0, 1e-9); // held 37 below
}

TEST(PropertyTable, MeanOverAnInterval) {
    const PropertyTable k = conductivity();
    // 550 C to 950 C: (11.44 + 9) / 2 over the 100 K up to 650 C, then 9 over 300 K.
    const double k550 = 20.0 - 11.0 * 350.0 / 450.0;
    const double want = (0.5 * (k550 + 9.0) * 100.0 + 9.0 * 300.0) / 400.0;
    EXPECT_NEAR(k.mean(823.15, 1223.15), want, 1e-12);
    EXPECT_NEAR(k.mean(1223.15, 823.15), want, 1e-12);               // either order
    EXPECT_GT(k.mean(823.15, 1223.15), k(0.5 * (823.15 + 1223.15))); // K is convex
    EXPECT_DOUBLE_EQ(k.mean(383.15, 383.15), 28.5);                  // a point: the value
    EXPECT_NEAR(k.mean(383.15, 383.15 + 1e-7), 28.5, 1e-8);          // no lost digits
}

// The segment is found by a scan on short tables and a bisection on long ones: both
// give std::upper_bound's segment, so the value is the same bits either way. A table
// of 40 points read at its points, between them, outside and at NaN, against the
// same table's first 12 points (scanned) where they overlap.
TEST(PropertyTable, ScanAndBisectionFindTheSameSegment) {
    std::vector<double> t, v;
    for (int k = 0; k < 40; ++k) {
        t.push_back(250.0 + 37.0 * k + 0.1 * k * k);
        v.push_back(10.0 + std::sin(0.7 * k));
    }
    const PropertyTable long_table(t, v);
    const PropertyTable short_table(std::vector<double>(t.begin(), t.begin() + 12),
                                    std::vector<double>(v.begin(), v.begin() + 12));
    const auto reference = [&](double x, std::size_t n) {
        // The former implementation: std::upper_bound, then the same formula.
        if (x <= t.front()) return v.front();
        if (x >= t[n - 1]) return v[n - 1];
        const auto k =
            std::clamp<std::size_t>(
                static_cast<std::size_t>(
                    std::upper_bound(t.begin(), t.begin() + static_cast<long>(n), x) - t.begin()),
                1, n - 1) -
            1;
        if (x == t[k]) return v[k];
        const double w = (x - t[k]) / (t[k + 1] - t[k]);
        return v[k] + w * (v[k + 1] - v[k]);
    };
    int checked = 0;
    for (double x = 200.0; x < 2000.0; x += 0.37, ++checked) {
        EXPECT_EQ(long_table(x), reference(x, 40)) << x;
        EXPECT_EQ(short_table(x), reference(x, 12)) << x;
    }
    for (std::size_t k = 0; k < 12; ++k) {
        EXPECT_EQ(short_table(t[k]), v[k]);
        EXPECT_EQ(long_table(t[k]), v[k]);
    }
    EXPECT_TRUE(std::isnan(short_table(std::nan(""))));
    EXPECT_TRUE(std::isnan(long_table(std::nan(""))));
    EXPECT_GT(checked, 4000);
}

// The explicit heat solver steps enthalpies and takes the temperature back from c_p's
// antiderivative: the inverse must return the temperature it was given, inside the
// table, at its points and outside it (held values), for rising and falling tables.
TEST(PropertyTable, InverseAntiderivativeReturnsTheTemperature) {
    const PropertyTable c_p({293.15, 473.15, 923.15}, {780.0, 1046.0, 1225.0});
    const PropertyTable falling = conductivity();
    const PropertyTable single({293.15}, {780.0});
    for (const PropertyTable* table : {&c_p, &falling, &single})
        for (double t = 100.0; t < 3000.0; t += 7.3) {
            EXPECT_NEAR(table->inverse_antiderivative(table->antiderivative(t)), t, 1e-9 * t);
        }
    for (const double t : c_p.temperatures())
        EXPECT_NEAR(c_p.inverse_antiderivative(c_p.antiderivative(t)), t, 1e-9 * t);
    // By hand: 10 K above 20 C takes 780 * 10 + (266 / 180) * 100 / 2 J/kg.
    EXPECT_NEAR(c_p.inverse_antiderivative(7800.0 + 266.0 / 180.0 * 50.0), 303.15, 1e-9);
}
