#pragma once
// Velocity Verlet for translation; for rotation the same kick-drift-kick with the
// drift an exact rotation of the quaternion by the half-step angular velocity:
//   w += dt/2 T/I;  q <- exp(dt w / 2) q;  (forces)  w += dt/2 T/I.
// Elements are spheres (isotropic inertia), so Euler's equations carry no
// gyroscopic term and this splitting is second order and time reversible; the
// quaternion stays unit because each drift is an exact unit rotation (it is
// renormalised against round-off).
#include "mechanics/element_state.hpp"

#include <vector>

namespace abrade::mechanics {

/// How the drift turns an orientation. Series (the default): the rotation from the
/// half angle's Taylor series to its sixth order, renormalised to first order; used
/// only when every half angle of a block of four is below kSeriesHalfAngle (else
/// exact), where the series' truncation is under a thousandth of double's rounding.
/// Exact: the unit quaternion of the angle's sine and cosine (Eigen's AngleAxis),
/// renormalised by a square root, as every series before 2026-12-18 was made. As
/// accurate; the series is cheaper (no sine, cosine, square root or division) and
/// rounds otherwise.
enum class Rotation { Exact, Series };
/// The largest half angle (rad) the series turns by: h^8 / 8! < 1e-19 there.
inline constexpr double kSeriesHalfAngle = 2e-2;

struct IntegratorSettings {
    double dt = 0.0;
    /// Cundall's local non-viscous damping (0 = off, the default): each force
    /// component is reduced by damping * |F| in the direction of the velocity.
    double local_damping = 0.0;
    Rotation rotation = Rotation::Series;
};

/// The integrator of a scene whose masses are set: it holds half the step over
/// each element's mass and inertia, so a step divides by neither (those divisions
/// were a tenth of the bonded step). The figures are the same bit for bit as
/// dividing each time: (dt / 2 / m) is the same number however often computed.
class Integrator {
  public:
    Integrator(const ElementState& s, IntegratorSettings settings);
    const IntegratorSettings& settings() const { return settings_; }
    /// Whether it was made for this step and these elements (their masses unchanged).
    bool fits(const ElementState& s, double dt) const {
        return dt == settings_.dt && static_cast<size_t>(s.size()) == kick_per_mass_.size();
    }
    /// First half kick and drift: v, w by half a step; x, q by a full step (q only
    /// when the state holds orientations). Then
    /// every force is set to load (zero when null) and every torque to zero, for the
    /// next force evaluation.
    /// ranges: where each thread's elements begin (threads + 1 entries, the last the
    /// element count), to run on the cores whose caches hold those elements from the
    /// force kernel that split them so; null or another count: even static halves.
    /// The split changes no result (each element's update is its own; the
    /// orientations are turned in the same blocks of four: a range starts at a
    /// multiple of four).
    void kick_drift(ElementState& s, const std::vector<Vec3>* load = nullptr,
                    const std::vector<Index>* ranges = nullptr) const;
    /// Second half kick with the new forces.
    void kick(ElementState& s, const std::vector<Index>* ranges = nullptr) const;
    /// kick_drift and kick on elements [from, to) only, for a caller that runs them
    /// inside its own parallel region (a state without orientations only).
    void kick_drift_range(ElementState& s, const std::vector<Vec3>* load, Index from,
                          Index to) const;
    void kick_range(ElementState& s, Index from, Index to) const;
    /// kick_drift on elements [from, to) inside a caller's parallel region, with or
    /// without orientations; from a multiple of four (so the orientations turn in
    /// kick_drift's blocks) unless it is to.
    void kick_drift_part(ElementState& s, const std::vector<Vec3>* load, Index from,
                         Index to) const;

  private:
    /// Applies damping and the fixed degrees of freedom to the half kick of element i.
    void half_kick(ElementState& s, Index i) const;
    /// kick_drift's oriented step on elements first .. first + 3, no local damping.
    void kick_drift_turn_four(ElementState& s, const std::vector<Vec3>* load, Index first) const;
    IntegratorSettings settings_;
    std::vector<double> kick_per_mass_, kick_per_inertia_; ///< dt / 2 / m, dt / 2 / I
};

/// q turned by the rotation vector angle (rad): exp(angle / 2) q, renormalised; the
/// same bits as Eigen's (AngleAxisd(|angle|, angle / |angle|) * q).normalized().
Quat rotated(const Vec3& angle, const Quat& q, Rotation rotation = Rotation::Exact);
/// Sets every force and torque to zero, for a first force evaluation.
void clear_forces(ElementState& s);

} // namespace abrade::mechanics
