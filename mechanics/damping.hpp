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

/// A moving frame the damping reads velocities in: its members' translation is
/// damped relative to `velocity` (servo_descent: the grain's descent is the servo's,
/// and damping it would only shake the grain about it).
struct DampingFrame {
    Vec3 velocity = Vec3::Zero();
    const std::vector<unsigned char>* members = nullptr; ///< 1 for the elements moving with it
};

struct Damping {
    double local = 0.0, viscous = 0.0; ///< -, 1/s
    std::vector<Index> set;            ///< the damped elements, each once
    /// Takes the damping forces out of s.f and s.torque; returns their power (W, <= 0),
    /// in the frame where one is given.
    double apply(ElementState& s, const DampingFrame* frame = nullptr) const;
    /// The same on the set's elements within [from, to) only (the set sorted), for a
    /// caller inside a parallel region; prepare() first, power() after all ranges.
    void prepare() const { power_.resize(set.size()); }
    void apply_range(ElementState& s, const DampingFrame* frame, Index from, Index to) const;
    /// The powers of the last apply or apply_ranges, summed in the set's order (W).
    double power() const;
    mutable std::vector<double> power_; ///< apply's per-element powers, summed in order

  private:
    void damp_one(ElementState& s, const DampingFrame* frame, Index k) const;
};

} // namespace abrade::mechanics
