#pragma once
// The workpiece (MODEL.md section 1): a rigid plane z = 0 under the body, sliding
// along a direction in its plane at a speed. One object, shared by the contact laws
// (friction acts along the sliding direction) and the heat sources (friction power
// is force times speed).
#include "core/types.hpp"

namespace abrade::mechanics {

struct Workpiece {
    Vec3 sliding_direction = Vec3(1, 0, 0); ///< unit, in the plane z = 0
    double speed = 30.0;                    ///< m/s
};

} // namespace abrade::mechanics
