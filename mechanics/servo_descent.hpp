#pragma once
// The rigid wheel's hold on a loaded grain along the load (effect servo_descent).
// Mass scaling slows the grain's deformation to a stable step, but it also makes
// its descent, as it wears, a heavy body's fall: a mass-scaled grain that loses
// its support takes tens of microseconds to come down by an element, and its
// inertia holds it off the workpiece (measured: the wear then depends on the
// density). Here the grain's mean velocity along the load's axis has no inertia
// (the real grain's is a millionth of the scaled one's): after every step it is
// set from the grain's force balance, as a servo-controlled wall's is in a
// quasi-static DEM test: it follows F_axis / c over a response time tau,
//   V' = (tau V + dt (F_axis / c + W)) / (tau + dt),  c = max(F_load / v_max, 4 K tau),
//   W' = W + dt F_axis K / (8 c^2),
// with F_axis the sum of the grain's forces along the axis before damping, v_max
// the speed of a grain nothing holds (|V|, |W| <= v_max) and K the stiffness of the
// grain's contacts with the workpieces. That is a descent of mass c tau against a
// dashpot c, at least critically damped on K, whose integral term W carries the
// grain down at the wear's steady pace with no force left unbalanced: without it
// the dashpot kept c V of the load off the contacts (a third, measured). tau (a
// tenth of the wave transit by default) keeps it stable against the contacts'
// dashpots (while their sum is below 2 tau / dt times c; V' = F / c, without it,
// chattered from step to step once the dashpots of the third body under the grain
// passed c). The grain's motion about its mean keeps the scaled masses. The grain
// is every element of the body's bonded part (a rattler of the packing, without
// beams, is not carried with it) that is neither in the third body, removed nor
// held along the axis.
#include "mechanics/element_state.hpp"

#include <utility>
#include <vector>

namespace abrade::mechanics {

class ServoDescent {
  public:
    /// axis: 0, 1, 2; load: N, the total load's magnitude; max_speed: m/s;
    /// response: s, tau; bonded: 1 for the elements the grain is made of (empty: all).
    ServoDescent(int axis, double load, double max_speed, double response,
                 std::vector<unsigned char> bonded)
        : axis_(axis), load_(load), max_speed_(max_speed), tau_(response),
          bonded_(std::move(bonded)) {}
    int axis() const { return axis_; }
    /// Which elements the servo carries now (1 each): every bonded element neither in
    /// the third body, removed nor held along the axis. The calls below use the last
    /// update: make one whenever the third body or the removals may have changed.
    const std::vector<unsigned char>& update_members(const ElementState& s,
                                                     const std::vector<unsigned char>& third);
    const std::vector<unsigned char>& members() const { return members_; }
    /// Before the step's first half kick: takes out of the grain's velocities the
    /// mean that half kick will add, so the grain drifts at the servo's velocity.
    void before_kick(ElementState& s, double dt) const;
    /// The grain's force along the axis, before damping takes its share.
    void note_forces(const ElementState& s);
    /// The same from each element's force along the axis (along[i] = s.f[i][axis()],
    /// taken before damping), summed in the same order.
    void note_forces(const std::vector<double>& along);
    /// After the second half kick: the grain's mean velocity along the axis set to
    /// the servo's, for the stiffness k (N/m) of its contacts with the workpieces.
    /// Returns the power the change put into the scaled masses' kinetic energy, in
    /// magnitude (W).
    double after_kick(ElementState& s, double dt, double k);
    /// kg, the descent's mass c tau at the last step.
    double mass() const { return mass_; }
    /// m/s, the servo's last velocity along the axis (negative: towards -axis).
    double velocity() const { return velocity_; }
    /// m/s, the fastest descent so far (in magnitude).
    double fastest() const { return fastest_; }
    /// m/s, the integral term W: the drift at the wear's pace.
    double drift() const { return drift_; }
    /// A checkpoint's: the last velocity and drift (the descent's state) and the fastest.
    void restore(double velocity, double drift, double fastest) {
        velocity_ = velocity;
        drift_ = drift;
        fastest_ = fastest;
    }

  private:
    int axis_;
    double load_, max_speed_, tau_;
    std::vector<unsigned char> bonded_, members_;
    double force_ = 0.0, velocity_ = 0.0, drift_ = 0.0, fastest_ = 0.0, mass_ = 0.0;
};

} // namespace abrade::mechanics
