#pragma once
// Boundary conditions and loads on a set of elements (conditions of the case
// file): a prescribed velocity (the set's translations held and moved at it) and a
// total force shared over the set, each times a piecewise-linear factor of time.
#include "core/types.hpp"
#include "mechanics/element_state.hpp"

#include <vector>

namespace abrade::mechanics {

/// A piecewise-linear factor of time, held after its last point; 1 without points.
struct Ramp {
    std::vector<double> times, factors;
    double operator()(double t) const;
};

struct PrescribedVelocity {
    std::vector<Index> set;
    Vec3 velocity = Vec3::Zero();
    Ramp ramp;
    unsigned char axes = FixX | FixY | FixZ; ///< the translations driven
    /// Holds the set's driven translations (once, at build).
    void hold(ElementState& s) const;
    /// Before the step that ends at t: the set's velocity at its middle.
    void apply(ElementState& s, double t_mid) const;
    /// Power of the forces on the set (what moving it costs), W.
    double power(const ElementState& s) const;
};

struct SetForce {
    std::vector<Index> set;
    std::vector<double> weight; ///< per member, summing to 1
    Vec3 total = Vec3::Zero();  ///< N
    Ramp ramp;
    /// Adds the force at time t into load.
    void add(std::vector<Vec3>& load, double t) const;
    double largest() const; ///< N, the most it reaches
};

} // namespace abrade::mechanics
