#pragma once
// Damping on a set of elements ([damping]): Cundall's local damping (each force and
// torque component reduced by `local` times its magnitude against the velocity) and
// viscous damping (-viscous m v, -viscous I w), on the degrees of freedom not held
// (a held one moves as prescribed). Applied to the step's forces once
// they are summed; the integrator's own local damping (IntegratorSettings) acts on
// every element and serves the calibrations.
#include "mechanics/element_state.hpp"

#include <vector>

namespace abrade::mechanics {

struct Damping {
    double local = 0.0, viscous = 0.0; ///< -, 1/s
    std::vector<Index> set;            ///< the damped elements
    /// Takes the damping forces out of s.f and s.torque; returns their power (W, <= 0).
    double apply(ElementState& s) const;
};

} // namespace abrade::mechanics
