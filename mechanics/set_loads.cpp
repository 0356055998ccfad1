#include "mechanics/set_loads.hpp"

#include <algorithm>
#include <cmath>

namespace abrade::mechanics {

double Ramp::operator()(double t) const {
    if (times.empty()) return 1.0;
    if (t <= times.front()) return factors.front();
    if (t >= times.back()) return factors.back();
    const auto k =
        static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    const double w = (t - times[k - 1]) / (times[k] - times[k - 1]);
    return factors[k - 1] + w * (factors[k] - factors[k - 1]);
}

void PrescribedVelocity::hold(ElementState& s) const {
    for (const Index i : set)
        s.fixed[i] |= axes;
}

void PrescribedVelocity::apply(ElementState& s, double t_mid) const {
    const Vec3 v = ramp(t_mid) * velocity;
    for (const Index i : set)
        for (int a = 0; a < 3; ++a)
            if (axes & (FixX << a)) s.v[i][a] = v[a];
}

double PrescribedVelocity::power(const ElementState& s) const {
    double p = 0.0;
    for (const Index i : set) {
        double fv = 0.0;
        for (int a = 0; a < 3; ++a)
            if (axes & (FixX << a)) fv += s.f[i][a] * s.v[i][a];
        p += std::abs(fv);
    }
    return p;
}

void SetForce::add(std::vector<Vec3>& load, double t) const {
    const Vec3 f = ramp(t) * total;
    for (size_t k = 0; k < set.size(); ++k)
        load[set[k]] += weight[k] * f;
}

double SetForce::largest() const {
    double m = ramp.factors.empty() ? 1.0 : 0.0;
    for (const double f : ramp.factors)
        m = std::max(m, std::abs(f));
    return m * total.norm();
}

} // namespace abrade::mechanics
