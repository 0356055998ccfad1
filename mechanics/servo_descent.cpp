#include "mechanics/servo_descent.hpp"

#include <algorithm>
#include <cmath>

namespace abrade::mechanics {

const std::vector<unsigned char>&
ServoDescent::update_members(const ElementState& s, const std::vector<unsigned char>& third) {
    members_.resize(static_cast<size_t>(s.size()));
    for (Index i = 0; i < s.size(); ++i) {
        const unsigned char f = s.fixed[i];
        members_[static_cast<size_t>(i)] = !removed(f) && !(f & (FixX << axis_)) &&
                                           (third.empty() || !third[i]) &&
                                           (bonded_.empty() || bonded_[i]);
    }
    return members_;
}

// Serial sums in element order: the same bits on any thread count.
void ServoDescent::before_kick(ElementState& s, double dt) const {
    double force = 0.0, mass = 0.0;
    for (Index i = 0; i < s.size(); ++i)
        if (members_[static_cast<size_t>(i)]) {
            force += s.f[i][axis_];
            mass += s.mass[i];
        }
    if (mass <= 0) return;
    const double shift = 0.5 * dt * force / mass;
    for (Index i = 0; i < s.size(); ++i)
        if (members_[static_cast<size_t>(i)]) s.v[i][axis_] -= shift;
}

void ServoDescent::note_forces(const ElementState& s) {
    double force = 0.0;
    for (Index i = 0; i < s.size(); ++i)
        if (members_[static_cast<size_t>(i)]) force += s.f[i][axis_];
    force_ = force;
}

void ServoDescent::note_forces(const std::vector<double>& along) {
    double force = 0.0;
    for (size_t i = 0; i < along.size(); ++i)
        if (members_[i]) force += along[i];
    force_ = force;
}

double ServoDescent::after_kick(ElementState& s, double dt, double k) {
    double momentum = 0.0, mass = 0.0;
    for (Index i = 0; i < s.size(); ++i)
        if (members_[static_cast<size_t>(i)]) {
            momentum += s.mass[i] * s.v[i][axis_];
            mass += s.mass[i];
        }
    if (mass <= 0) return 0.0;
    const double mean = momentum / mass;
    const double c = std::max(load_ / max_speed_, 4.0 * k * tau_);
    // The integral term: the drift W the grain needs at a steady wear pace, gathered
    // over T_i = 8 c / K (a proportional-integral loop on K damped 1.4 times
    // critically; no contacts, no gathering). Without it the dashpot c held c V of
    // the load off the contacts at the wear's pace V (measured: a third).
    if (k > 0)
        drift_ = std::clamp(drift_ + dt * force_ * k / (8.0 * c * c), -max_speed_, max_speed_);
    velocity_ = std::clamp((tau_ * velocity_ + dt * (force_ / c + drift_)) / (tau_ + dt),
                           -max_speed_, max_speed_);
    mass_ = c * tau_;
    fastest_ = std::max(fastest_, std::abs(velocity_));
    const double shift = velocity_ - mean;
    for (Index i = 0; i < s.size(); ++i)
        if (members_[static_cast<size_t>(i)]) s.v[i][axis_] += shift;
    return 0.5 * mass * std::abs(velocity_ * velocity_ - mean * mean) / dt;
}

} // namespace abrade::mechanics
