#include "core/shape.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace abrade;
using namespace abrade::core;

TEST(Shape, HalfSphereRestsOnThePlaneFlatTopUp) {
    Shape s;
    s.kind = ShapeKind::HalfSphere;
    s.radius = 1.0;
    EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 0)), 0.0, 1e-15);    // lowest point
    EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 1)), 0.0, 1e-15);    // flat top
    EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 0.5)), -0.5, 1e-15); // inside
    EXPECT_GT(s.signed_distance(Vec3(0, 0, 1.5)), 0.0);
    EXPECT_NEAR(s.volume(), 2.0 / 3.0 * kPi, 1e-14);
    EXPECT_DOUBLE_EQ(s.top_radius(), 1.0);
}

TEST(Shape, CapVolumeAndTopRadius) {
    Shape s;
    s.kind = ShapeKind::Cap;
    s.radius = 150e-6;
    s.height = 150e-6 - std::sqrt(150e-6 * 150e-6 - 106e-6 * 106e-6);
    EXPECT_NEAR(s.top_radius(), 106e-6, 1e-12);
    EXPECT_NEAR(s.volume(), kPi * s.height * s.height * (3 * s.radius - s.height) / 3, 1e-24);
    // a cap cut at the equator is the half sphere
    Shape half = s;
    half.height = s.radius;
    Shape hs;
    hs.kind = ShapeKind::HalfSphere;
    hs.radius = s.radius;
    EXPECT_NEAR(half.volume(), hs.volume(), 1e-24);
}

TEST(Shape, WallPushSumsEveryOverlappedFace) {
    Shape b;
    b.kind = ShapeKind::Box;
    b.size = Vec3(2, 2, 2);
    // A sphere of radius 0.2 in the corner at x = -1, z = 0, overlapping both faces by 0.1.
    const Vec3 f = b.wall_push(Vec3(-0.9, 0.0, 0.1), 0.2);
    EXPECT_NEAR(f.x(), 0.1, 1e-12);
    EXPECT_NEAR(f.z(), 0.1, 1e-12);
    EXPECT_NEAR(f.y(), 0.0, 1e-12);
    EXPECT_EQ(b.wall_push(Vec3(0, 0, 1), 0.2), Vec3::Zero());
}

TEST(Shape, CylinderAndSphereVolumes) {
    Shape c;
    c.kind = ShapeKind::Cylinder;
    c.radius = 2;
    c.height = 3;
    EXPECT_NEAR(c.volume(), kPi * 12, 1e-12);
    EXPECT_NEAR(c.signed_distance(Vec3(1.5, 0, 1.5)), -0.5, 1e-12);
    Shape s;
    s.kind = ShapeKind::Sphere;
    s.radius = 1;
    EXPECT_NEAR(s.signed_distance(Vec3(0, 0, 1)), -1.0, 1e-15);
}
