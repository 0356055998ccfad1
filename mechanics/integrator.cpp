#include "mechanics/integrator.hpp"

#include <cmath>

namespace abrade::mechanics {

namespace {
// Applies damping and the fixed degrees of freedom to the acceleration of one element.
inline void half_kick(ElementState& s, Index i, double h, double damping) {
    Vec3 f = s.f[i], t = s.torque[i];
    if (damping > 0) {
        for (int a = 0; a < 3; ++a) {
            f[a] -= damping * std::abs(f[a]) * (s.v[i][a] > 0 ? 1.0 : s.v[i][a] < 0 ? -1.0 : 0.0);
            t[a] -= damping * std::abs(t[a]) * (s.w[i][a] > 0 ? 1.0 : s.w[i][a] < 0 ? -1.0 : 0.0);
        }
    }
    const unsigned char fx = s.fixed[i];
    Vec3 dv = (h / s.mass[i]) * f;
    if (fx & FixX) dv.x() = 0;
    if (fx & FixY) dv.y() = 0;
    if (fx & FixZ) dv.z() = 0;
    s.v[i] += dv;
    if (!(fx & FixRotation)) s.w[i] += (h / s.inertia[i]) * t;
}
} // namespace

void kick_drift(ElementState& s, const IntegratorSettings& settings) {
    const double dt = settings.dt, h = 0.5 * dt;
    const Index n = s.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        half_kick(s, i, h, settings.local_damping);
        s.x[i] += dt * s.v[i];
        const Vec3 angle = dt * s.w[i];
        const double a = angle.norm();
        if (a > 0) {
            const Quat dq(Eigen::AngleAxisd(a, angle / a));
            s.q[i] = (dq * s.q[i]).normalized();
        }
    }
}

void clear_forces(ElementState& s) {
    const Index n = s.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        s.f[i].setZero();
        s.torque[i].setZero();
    }
}

void kick(ElementState& s, const IntegratorSettings& settings) {
    const double h = 0.5 * settings.dt;
    const Index n = s.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
        half_kick(s, i, h, settings.local_damping);
}

} // namespace abrade::mechanics
