#pragma once
// A workpiece (MODEL.md section 1): a rigid plane the body's elements press on,
// sliding along a direction in its plane at a speed. The paper's workpiece is the
// plane z = 0 under the body, sliding along +x; a case may give any number of
// planes ([plane.NAME]). One object, shared by the contact laws (friction acts
// along the sliding direction) and the heat sources (friction power is force times
// speed).
#include "core/types.hpp"

#include <string>

namespace abrade::mechanics {

struct Workpiece {
    std::string name = "workpiece";
    Vec3 point = Vec3::Zero();              ///< a point of the plane
    Vec3 normal = Vec3(0, 0, 1);            ///< unit, towards the body
    Vec3 sliding_direction = Vec3(1, 0, 0); ///< unit, in the plane
    double speed = 30.0;                    ///< m/s
    double friction = 0.7;                  ///< mu against this plane (effect friction)
    /// Signed distance of a sphere's surface from the plane (< 0: overlap).
    double gap(const Vec3& centre, double radius) const {
        return (centre - point).dot(normal) - radius;
    }
};

} // namespace abrade::mechanics
