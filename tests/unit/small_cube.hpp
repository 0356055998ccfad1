#pragma once
// The thermal unit tests' body: a 30 um cube packed with 3 um elements (about 130).
#include "core/packing.hpp"

namespace abrade::test {

inline core::Body small_cube() {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Box;
    p.shape.size = Vec3(30e-6, 30e-6, 30e-6);
    p.radius_mean = 3e-6;
    return core::pack(p);
}

} // namespace abrade::test
