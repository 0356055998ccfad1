#pragma once
// Critical time step of the explicit integrator: a Gershgorin bound on the largest
// eigenvalue of M^-1/2 K M^-1/2 summed over every element's beams and contacts,
// translational and rotational rows; dt_crit = 2 / sqrt(lambda_max). Gershgorin
// over-estimates lambda, so the estimate errs on the safe (small) side.
#include "mechanics/cohesive_beams.hpp"

#include <cmath>

namespace abrade::mechanics {

struct CriticalStep {
    double dt = kInf;
    Index element = -1; ///< the element that sets it
    bool rotational = false;
};

/// contact_stiffness: normal stiffness of a contact each element may carry (0: none).
CriticalStep critical_time_step(const ElementState& s, const CohesiveBeams* beams,
                                double contact_stiffness);

/// The same step with viscous damping beta (1/s: a force -beta m v) on every element:
/// the central difference of a damped oscillator is stable up to
/// (2 / omega) (sqrt(1 + zeta^2) - zeta), zeta = beta / (2 omega), omega = 2 / dt
/// undamped; a drag alone up to 2 / beta.
inline CriticalStep with_viscous_damping(CriticalStep c, double beta) {
    if (!(beta > 0) || !(c.dt < kInf)) return c;
    const double omega = 2.0 / c.dt, zeta = beta / (2.0 * omega);
    c.dt = 2.0 / omega / (std::sqrt(1.0 + zeta * zeta) + zeta); // no cancellation
    return c;
}

} // namespace abrade::mechanics
