#include "core/packing.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cstring>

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

TEST(Packing, SameSeedSameBodyBitForBit) {
    const Body a = pack(small_half_sphere());
    const Body b = pack(small_half_sphere());
    ASSERT_EQ(a.elements.size(), b.elements.size());
    ASSERT_EQ(a.beams.size(), b.beams.size());
    EXPECT_EQ(std::memcmp(a.elements.position.data(), b.elements.position.data(),
                          sizeof(Vec3) * a.elements.position.size()),
              0);
    EXPECT_EQ(a.beams.i, b.beams.i);
    EXPECT_EQ(a.beams.j, b.beams.j);
    EXPECT_EQ(a.fingerprint, b.fingerprint);
    const Body c = pack(small_half_sphere(2));
    EXPECT_NE(a.elements.position[0], c.elements.position[0]);
    EXPECT_NE(a.fingerprint, c.fingerprint);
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
