#include "core/errors.hpp"
#include "core/neighbour_grid.hpp"
#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <omp.h>

using namespace abrade;
using namespace abrade::core;

namespace {
struct Points {
    std::vector<Vec3> x;
    std::vector<double> r;
};
// n points in the box [0, a] x [0, a] x [0, a / 2], radii 0.3-0.6.
Points random_points(std::uint64_t seed, size_t n, double a) {
    Rng rng(seed);
    Points p{std::vector<Vec3>(n), std::vector<double>(n)};
    for (size_t i = 0; i < n; ++i) {
        p.x[i] = Vec3(rng.uniform(0, a), rng.uniform(0, a), rng.uniform(0, a / 2));
        p.r[i] = rng.uniform(0.3, 0.6);
    }
    return p;
}

void expect_brute_force(const std::vector<Vec3>& x, const std::vector<double>& r, double skin) {
    const NeighbourList list = build_neighbour_list(x, r, skin);
    for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
        std::vector<Index> want;
        for (Index j = 0; j < static_cast<Index>(x.size()); ++j)
            if (j != i && (x[i] - x[j]).norm() < r[i] + r[j] + skin) want.push_back(j);
        const auto row = list.row(i);
        ASSERT_EQ(std::vector<Index>(row.begin(), row.end()), want) << "row " << i;
    }
}
} // namespace

TEST(NeighbourList, MatchesBruteForce) {
    const Points p = random_points(3, 600, 10.0);
    expect_brute_force(p.x, p.r, 0.2);
    // Each thread lists its own rows: on any count, the same rows.
    const int before = omp_get_max_threads();
    for (const int threads : {1, 3}) {
        omp_set_num_threads(threads);
        expect_brute_force(p.x, p.r, 0.2);
    }
    omp_set_num_threads(before);
}

// An element flung far off (a run blowing up between two checks of the energy watch)
// must not ask for a grid of 1e27 cells: the cells grow instead, and the list stays
// right.
TEST(NeighbourList, FarFlungElementKeepsTheGridSmall) {
    Points p = random_points(5, 300, 6.0);
    std::vector<Vec3>& x = p.x;
    x[7] = Vec3(3e9, -2e9, 5e8);
    x[8] = x[7] + Vec3(0.5, 0.0, 0.0); // a neighbour out there too
    expect_brute_force(x, p.r, 0.2);
    NeighbourGrid grid;
    grid.build(x, 1.4);
    const long last = grid.cell_of(Vec3(1e12, 1e12, 1e12)); // the far corner, clamped
    EXPECT_LT(last, 64L * 300 + 4096);
    EXPECT_GE(grid.cell_of(Vec3(-1e300, 0, 0)), 0);
}

TEST(NeighbourList, NonFinitePositionIsANumericalError) {
    std::vector<Vec3> x(20, Vec3::Zero());
    for (size_t i = 0; i < x.size(); ++i)
        x[i] = Vec3(static_cast<double>(i), 0, 0);
    x[11].y() = std::nan("");
    const std::vector<double> r(20, 0.4);
    try {
        (void)build_neighbour_list(x, r, 0.1);
        FAIL() << "no error";
    } catch (const NumericalError& e) {
        EXPECT_NE(std::string(e.what()).find("element 11"), std::string::npos) << e.what();
    }
}
