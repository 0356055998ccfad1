#include "mechanics/damping.hpp"

#include <cmath>

namespace abrade::mechanics {

double Damping::apply(ElementState& s, const DampingFrame* frame) const {
    const auto m = static_cast<Index>(set.size());
    power_.resize(set.size());
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < m; ++k) {
        const Index i = set[static_cast<size_t>(k)];
        const Vec3 v = frame && (*frame->members)[static_cast<size_t>(i)]
                           ? Vec3(s.v[i] - frame->velocity)
                           : s.v[i];
        Vec3 df = -viscous * s.mass[i] * v;
        Vec3 dm = -viscous * s.inertia[i] * s.w[i];
        // A held degree of freedom moves as prescribed: damping it would only
        // falsify the force it reads (a platen's reaction) and the energy taken out.
        const unsigned char held = s.fixed[i];
        for (int a = 0; a < 3; ++a) {
            if (held & (FixX << a))
                df[a] = 0.0;
            else
                df[a] -= local * std::abs(s.f[i][a]) * sign_of(v[a]);
            if (held & FixRotation)
                dm[a] = 0.0;
            else
                dm[a] -= local * std::abs(s.torque[i][a]) * sign_of(s.w[i][a]);
        }
        s.f[i] += df;
        s.torque[i] += dm;
        power_[static_cast<size_t>(k)] = df.dot(v) + dm.dot(s.w[i]);
    }
    // Summed in the set's order: the same bits on any thread count.
    double power = 0.0;
    for (const double p : power_)
        power += p;
    return power;
}

} // namespace abrade::mechanics
