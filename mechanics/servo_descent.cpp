#include "mechanics/servo_descent.hpp"

#include <algorithm>
#include <cmath>

namespace abrade::mechanics {

bool ServoDescent::in_grain(const ElementState& s, const std::vector<unsigned char>& third,
                            Index i) const {
    const unsigned char f = s.fixed[i];
    return !removed(f) && !(f & (FixX << axis_)) && (third.empty() || !third[i]) &&
           (bonded_.empty() || bonded_[i]);
}

// Serial sums in element order: the same bits on any thread count.
void ServoDescent::before_kick(ElementState& s, const std::vector<unsigned char>& third,
                               double dt) const {
    double force = 0.0, mass = 0.0;
    for (Index i = 0; i < s.size(); ++i)
        if (in_grain(s, third, i)) {
            force += s.f[i][axis_];
            mass += s.mass[i];
        }
    if (mass <= 0) return;
    const double shift = 0.5 * dt * force / mass;
    for (Index i = 0; i < s.size(); ++i)
        if (in_grain(s, third, i)) s.v[i][axis_] -= shift;
}

void ServoDescent::note_forces(const ElementState& s, const std::vector<unsigned char>& third) {
    double force = 0.0;
    for (Index i = 0; i < s.size(); ++i)
        if (in_grain(s, third, i)) force += s.f[i][axis_];
    force_ = force;
}

double ServoDescent::after_kick(ElementState& s, const std::vector<unsigned char>& third, double dt,
                                double k) {
    double momentum = 0.0, mass = 0.0;
    for (Index i = 0; i < s.size(); ++i)
        if (in_grain(s, third, i)) {
            momentum += s.mass[i] * s.v[i][axis_];
            mass += s.mass[i];
        }
    if (mass <= 0) return 0.0;
    const double mean = momentum / mass;
    const double c = std::max(load_ / max_speed_, 4.0 * k * tau_);
    velocity_ = (tau_ * velocity_ + dt * force_ / c) / (tau_ + dt);
    mass_ = c * tau_;
    fastest_ = std::max(fastest_, std::abs(velocity_));
    const double shift = velocity_ - mean;
    for (Index i = 0; i < s.size(); ++i)
        if (in_grain(s, third, i)) s.v[i][axis_] += shift;
    return 0.5 * mass * std::abs(velocity_ * velocity_ - mean * mean) / dt;
}

} // namespace abrade::mechanics
