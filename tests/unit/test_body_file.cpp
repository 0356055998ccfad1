#include "core/packing.hpp"
#include "tests/test_util.hpp"
#include "viz/body_file.hpp"

#include <gtest/gtest.h>

using namespace abrade;

TEST(BodyFile, RoundTripIsExact) {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Sphere;
    p.shape.radius = 20e-6;
    p.radius_mean = 3e-6;
    const core::Body b = core::pack(p);
    const auto file = test::temp_dir("body_file_rt") / "body.h5";
    viz::save_body(b, file);
    const auto loaded = viz::load_body(file, b.fingerprint);
    ASSERT_TRUE(loaded.has_value());
    EXPECT_EQ(loaded->elements.radius, b.elements.radius);
    EXPECT_EQ(loaded->elements.position, b.elements.position);
    EXPECT_EQ(loaded->beams.i, b.beams.i);
    EXPECT_EQ(loaded->beams.length0, b.beams.length0);
    EXPECT_FALSE(viz::load_body(file, b.fingerprint + 1).has_value());
}
