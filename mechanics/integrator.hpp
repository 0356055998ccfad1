#pragma once
// Velocity Verlet for translation; for rotation the same kick-drift-kick with the
// drift an exact rotation of the quaternion by the half-step angular velocity:
//   w += dt/2 T/I;  q <- exp(dt w / 2) q;  (forces)  w += dt/2 T/I.
// Elements are spheres (isotropic inertia), so Euler's equations carry no
// gyroscopic term and this splitting is second order and time reversible; the
// quaternion stays unit because each drift is an exact unit rotation (it is
// renormalised against round-off).
#include "mechanics/element_state.hpp"

namespace abrade::mechanics {

struct IntegratorSettings {
    double dt = 0.0;
    /// Cundall's local non-viscous damping (0 = off, the default): each force
    /// component is reduced by damping * |F| in the direction of the velocity.
    double local_damping = 0.0;
};

/// First half kick and drift: v, w by half a step; x, q by a full step.
void kick_drift(ElementState& s, const IntegratorSettings& settings);
/// Sets every force and torque to zero, for the next force evaluation.
void clear_forces(ElementState& s);
/// Second half kick with the new forces.
void kick(ElementState& s, const IntegratorSettings& settings);

} // namespace abrade::mechanics
