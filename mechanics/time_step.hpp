#pragma once
// Critical time step of the explicit integrator: a Gershgorin bound on the largest
// eigenvalue of M^-1/2 K M^-1/2 summed over every element's beams and contacts,
// translational and rotational rows; dt_crit = 2 / sqrt(lambda_max). Gershgorin
// over-estimates lambda, so the estimate errs on the safe (small) side.
#include "mechanics/cohesive_beams.hpp"

namespace abrade::mechanics {

struct CriticalStep {
    double dt = kInf;
    Index element = -1; ///< the element that sets it
    bool rotational = false;
};

/// contact_stiffness: normal stiffness of a contact each element may carry (0: none).
CriticalStep critical_time_step(const ElementState& s, const CohesiveBeams* beams,
                                double contact_stiffness);

} // namespace abrade::mechanics
