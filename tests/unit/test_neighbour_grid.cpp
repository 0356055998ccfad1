#include "core/neighbour_grid.hpp"
#include "core/rng.hpp"

#include <gtest/gtest.h>

using namespace abrade;
using namespace abrade::core;

TEST(NeighbourList, MatchesBruteForce) {
    Rng rng(3);
    std::vector<Vec3> x(600);
    std::vector<double> r(600);
    for (size_t i = 0; i < x.size(); ++i) {
        x[i] = Vec3(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 5));
        r[i] = rng.uniform(0.3, 0.6);
    }
    const double skin = 0.2;
    const NeighbourList list = build_neighbour_list(x, r, skin);
    for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
        std::vector<Index> want;
        for (Index j = 0; j < static_cast<Index>(x.size()); ++j)
            if (j != i && (x[i] - x[j]).norm() < r[i] + r[j] + skin) want.push_back(j);
        const auto row = list.row(i);
        ASSERT_EQ(std::vector<Index>(row.begin(), row.end()), want) << "row " << i;
    }
}
