#pragma once
// Mechanical state of the elements, structure of arrays. Owned by mechanics, so a
// scene without mechanics allocates none of it.
#include "core/element_store.hpp"
#include "core/state_io.hpp"
#include "core/types.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace abrade::mechanics {

using Quat = Eigen::Quaterniond;

/// Bits of ElementState::fixed: a set bit holds that degree of freedom. Removed: the
/// element has left the scene (molten third body the workpiece carried off): held in
/// every degree of freedom, and no contact sees it.
enum FixedDof : unsigned char { FixX = 1, FixY = 2, FixZ = 4, FixRotation = 8, Removed = 16 };
inline bool removed(unsigned char fixed) {
    return (fixed & Removed) != 0;
}

/// 1, -1 or 0 (also for NaN), without a branch: local damping takes a velocity's
/// sign, which is data, and branches on it mispredicted.
inline double sign_of(double x) {
    return static_cast<double>((x > 0) - (x < 0));
}

struct ElementState {
    std::vector<Vec3> x; ///< m, centre
    std::vector<Vec3> v; ///< m/s
    /// Orientation, unit quaternion (body to world); only beams read it, so a scene
    /// without them holds none (empty) and the integrator turns none.
    std::vector<Quat> q;
    std::vector<Vec3> w;         ///< rad/s, angular velocity in the world frame
    std::vector<Vec3> f;         ///< N, force of the current step
    std::vector<Vec3> torque;    ///< N m
    std::vector<double> mass;    ///< kg (with mass scaling, when asked)
    std::vector<double> inertia; ///< kg m^2, 2/5 m R^2
    std::vector<unsigned char> fixed;

    Index size() const { return static_cast<Index>(x.size()); }
    /// Whether it holds orientations (one per element).
    bool oriented() const { return !q.empty(); }
    /// Frees the orientations, for a scene nothing of which reads them.
    void drop_orientations() { std::vector<Quat>().swap(q); }
    /// At rest at the body's positions, identity orientations, masses from density.
    static ElementState at_rest(const core::ElementStore& e, double density);
    double kinetic_energy() const;
    Vec3 linear_momentum() const;
    /// About the origin: sum m x x v + I w.
    Vec3 angular_momentum() const;
    /// Bytes held by the arrays (capacities), for the memory figures.
    std::size_t memory_bytes() const;
    /// Checkpoint: what the integrator's next step reads (positions, velocities,
    /// orientations when it holds them, angular velocities, the last step's forces,
    /// which Verlet's first half-kick uses, and the held degrees of freedom).
    void save(core::StateWriter& out) const;
    void restore(const core::StateReader& in);
};

} // namespace abrade::mechanics
