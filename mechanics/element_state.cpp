#include "mechanics/element_state.hpp"

namespace abrade::mechanics {

ElementState ElementState::at_rest(const core::ElementStore& e, double density) {
    ElementState s;
    const auto n = static_cast<size_t>(e.size());
    s.x = e.position;
    s.v.assign(n, Vec3::Zero());
    s.q.assign(n, Quat::Identity());
    s.w.assign(n, Vec3::Zero());
    s.f.assign(n, Vec3::Zero());
    s.torque.assign(n, Vec3::Zero());
    s.mass.resize(n);
    s.inertia.resize(n);
    s.fixed.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
        s.mass[i] = density * e.volume(static_cast<Index>(i));
        s.inertia[i] = 0.4 * s.mass[i] * e.radius[i] * e.radius[i];
    }
    return s;
}

double ElementState::kinetic_energy() const {
    double k = 0.0;
    for (Index i = 0; i < size(); ++i)
        k += 0.5 * mass[i] * v[i].squaredNorm() + 0.5 * inertia[i] * w[i].squaredNorm();
    return k;
}

Vec3 ElementState::linear_momentum() const {
    Vec3 p = Vec3::Zero();
    for (Index i = 0; i < size(); ++i)
        p += mass[i] * v[i];
    return p;
}

Vec3 ElementState::angular_momentum() const {
    Vec3 l = Vec3::Zero();
    for (Index i = 0; i < size(); ++i)
        l += mass[i] * x[i].cross(v[i]) + inertia[i] * w[i];
    return l;
}

std::size_t ElementState::memory_bytes() const {
    return capacity_bytes(x) + capacity_bytes(v) + capacity_bytes(q) + capacity_bytes(w) +
           capacity_bytes(f) + capacity_bytes(torque) + capacity_bytes(mass) +
           capacity_bytes(inertia) + capacity_bytes(fixed);
}

} // namespace abrade::mechanics
