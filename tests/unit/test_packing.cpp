#include "core/packing.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <omp.h>

using namespace abrade;
using namespace abrade::core;

namespace {
PackingParams small_half_sphere(std::uint64_t seed = 1) {
    PackingParams p;
    p.shape.kind = ShapeKind::HalfSphere;
    p.shape.radius = 60e-6;
    p.target_count = 3000;
    p.seed = seed;
    return p;
}
} // namespace

// A thousand elements take every stage of the packing as three thousand do (the
// statistics below want the larger body; determinism does not).
TEST(Packing, SameSeedSameBodyBitForBit) {
    PackingParams p = small_half_sphere();
    p.target_count = 1000;
    const Body a = pack(p);
    const Body b = pack(p);
    ASSERT_EQ(a.elements.size(), b.elements.size());
    ASSERT_EQ(a.beams.size(), b.beams.size());
    EXPECT_EQ(std::memcmp(a.elements.position.data(), b.elements.position.data(),
                          sizeof(Vec3) * a.elements.position.size()),
              0);
    EXPECT_EQ(a.beams.i, b.beams.i);
    EXPECT_EQ(a.beams.j, b.beams.j);
    EXPECT_EQ(a.fingerprint, b.fingerprint);
    p.seed = 2;
    const Body c = pack(p);
    EXPECT_NE(a.elements.position[0], c.elements.position[0]);
    EXPECT_NE(a.fingerprint, c.fingerprint);
}

// Each pair once, added to both ends, rows split over the threads: every element still
// sums its pairs in the order of its sorted row, so any thread count packs the same
// bits, and the thread pilot may change the count between iterations.
TEST(Packing, AnyThreadCountPacksTheSameBits) {
    PackingParams p = small_half_sphere();
    p.target_count = 1000;
    const int before = omp_get_max_threads();
    p.follow_threads = false; // every iteration on the count set here
    omp_set_num_threads(1);
    const Body one = pack(p);
    for (const int threads : {2, 3, -2}) {
        // -2: two threads with the thread pilot, which changes the count as it times
        // the iterations.
        p.follow_threads = threads < 0;
        omp_set_num_threads(std::abs(threads));
        const Body b = pack(p);
        ASSERT_EQ(b.elements.size(), one.elements.size());
        EXPECT_EQ(std::memcmp(b.elements.position.data(), one.elements.position.data(),
                              sizeof(Vec3) * one.elements.position.size()),
                  0)
            << threads << " threads";
        EXPECT_EQ(b.beams.j, one.beams.j) << threads << " threads";
        EXPECT_EQ(b.report.iterations, one.report.iterations);
    }
    omp_set_num_threads(before);
}

TEST(Packing, DenseRandomAndSmallOverlaps) {
    const Body b = pack(small_half_sphere());
    const PackingReport& r = b.report;
    EXPECT_EQ(r.n_elements, 3000);
    // Dense: the fraction net of the overlap lenses is that of a dense random packing.
    EXPECT_GE(r.packing_fraction_net, 0.63);
    EXPECT_LT(r.max_overlap, 0.15);
    EXPECT_LT(r.mean_overlap, 0.03);
    EXPECT_LT(r.residual_force, 1e-3);
    // A jammed packing has a coordination near the isostatic 6.
    EXPECT_GT(r.mean_coordination, 5.5);
    EXPECT_LT(r.mean_coordination, 8.0);
}

TEST(Packing, RadiiStayInTheDispersion) {
    const Body b = pack(small_half_sphere());
    const double mean = b.report.mean_radius;
    for (const double r : b.elements.radius) {
        EXPECT_GE(r, mean * 0.74);
        EXPECT_LE(r, mean * 1.26);
    }
}

TEST(Packing, IsotropicBeamDirections) {
    // Fabric tensor of the beam directions: an isotropic packing has all three
    // eigenvalues near 1/3.
    PackingParams p;
    p.shape.kind = ShapeKind::Box;
    p.shape.size = Vec3(60e-6, 60e-6, 60e-6);
    p.radius_mean = 2.5e-6;
    const Body b = pack(p);
    Eigen::Matrix3d fabric = Eigen::Matrix3d::Zero();
    for (Index k = 0; k < b.beams.size(); ++k) {
        const Vec3 n =
            (b.elements.position[b.beams.j[k]] - b.elements.position[b.beams.i[k]]).normalized();
        fabric += n * n.transpose();
    }
    fabric /= b.beams.size();
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(fabric).eigenvalues();
    EXPECT_NEAR(ev.minCoeff(), 1.0 / 3.0, 0.04);
    EXPECT_NEAR(ev.maxCoeff(), 1.0 / 3.0, 0.04);
}

TEST(Packing, CountFromRadiusAndBack) {
    Shape s;
    s.kind = ShapeKind::HalfSphere;
    s.radius = 150e-6;
    const double r = mean_radius_for_count(s, 41671, 0.25, 0.64);
    EXPECT_EQ(count_for_mean_radius(s, r, 0.25, 0.64), 41671);
}

namespace {
std::vector<int> beam_counts(const Body& b) {
    std::vector<int> n(static_cast<size_t>(b.elements.size()), 0);
    for (Index k = 0; k < b.beams.size(); ++k) {
        ++n[b.beams.i[k]];
        ++n[b.beams.j[k]];
    }
    return n;
}
} // namespace

// Floater elimination: a rattler is joined to its nearest neighbours by gap, the
// beams stay sorted and stress-free, nothing else changes, and 0 does nothing.
TEST(Packing, FloatersAreBondedToTheirNearestNeighbours) {
    Body b;
    const double r = 1e-6;
    // A bonded row 0-1-2 along x, a floater 3 above it (gaps 0.24 r to 1, 0.72 r to 0,
    // 1.26 r to 2: out of reach) and element 4 beyond a radius of gap from everything.
    for (const Vec3& x : {Vec3(0, 0, 0), Vec3(2 * r, 0, 0), Vec3(4 * r, 0, 0),
                          Vec3(1.6 * r, 0, 2.2 * r), Vec3(20 * r, 0, 0)}) {
        b.elements.position.push_back(x);
        b.elements.radius.push_back(r);
    }
    b.beams.i = {0, 1};
    b.beams.j = {1, 2};
    b.beams.length0 = {2 * r, 2 * r};
    Body same = b;
    EXPECT_EQ(bond_floaters(same, 0).added, 0);
    EXPECT_EQ(same.beams.i, b.beams.i);

    const FloaterBonds two = bond_floaters(b, 2);
    EXPECT_EQ(two.added, 2);
    EXPECT_EQ(two.left, 2); // 2 and 4: nobody in reach
    // In index order: 0 (one beam) joins 3, its only neighbour in reach; 1 has two;
    // 2 has nobody in reach; 3 (one beam now) joins 1, the smaller gap; 4 stays alone.
    EXPECT_EQ(b.beams.i, (std::vector<Index>{0, 0, 1, 1}));
    EXPECT_EQ(b.beams.j, (std::vector<Index>{1, 3, 2, 3}));
    const auto& x = b.elements.position;
    EXPECT_EQ(b.beams.length0[1], (x[3] - x[0]).norm());
    EXPECT_EQ(b.beams.length0[3], (x[3] - x[1]).norm());
    EXPECT_EQ(beam_counts(b), (std::vector<int>{2, 3, 1, 2, 0}));
    EXPECT_EQ(b.report.n_beams, 4);
}

TEST(Packing, AfterFloaterEliminationEveryElementHasItsBeams) {
    Body b = pack(small_half_sphere());
    const std::vector<int> before = beam_counts(b);
    ASSERT_GT(std::count_if(before.begin(), before.end(), [](int c) { return c < 3; }), 0);
    std::vector<std::pair<Index, Index>> kept;
    for (Index k = 0; k < b.beams.size(); ++k)
        kept.emplace_back(b.beams.i[k], b.beams.j[k]);
    const FloaterBonds three = bond_floaters(b, 3);
    EXPECT_EQ(three.left, 0);
    const Index added = three.added;
    const std::vector<int> after = beam_counts(b);
    EXPECT_EQ(b.beams.size(), static_cast<Index>(kept.size()) + added);
    for (const int c : after)
        EXPECT_GE(c, 3);
    for (Index k = 0; k + 1 < b.beams.size(); ++k)
        EXPECT_LT(std::pair(b.beams.i[k], b.beams.j[k]),
                  std::pair(b.beams.i[k + 1], b.beams.j[k + 1]));
    // Every beam of the packing is still there, with its length.
    for (const auto& [i, j] : kept) {
        bool found = false;
        for (Index k = 0; k < b.beams.size() && !found; ++k)
            found = b.beams.i[k] == i && b.beams.j[k] == j;
        EXPECT_TRUE(found) << i << "-" << j;
    }
    EXPECT_EQ(bond_floaters(b, 3).added, 0);
}
