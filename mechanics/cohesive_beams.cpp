#include "mechanics/cohesive_beams.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace abrade::mechanics {

namespace {
/// Everything one beam's forces, stresses and energy follow from, in one place for
/// the three users. (The expressions keep the operation order of the first kernel,
/// so results did not move by a bit when it was made faster.)
struct Kinematics {
    Vec3 d, n, phi_i, phi_j, mi, mj;
    double len, axial, kb, psi, torsion;
};

template <class Hot>
[[gnu::always_inline]] inline Kinematics kinematics(const Hot& b, const ElementState& s) {
    Kinematics k;
    k.d = s.x[b.j] - s.x[b.i];
    k.len = k.d.norm();
    k.n = k.d / k.len;
    k.axial = b.ea * ((k.len - b.l0) / b.l0); // tension > 0

    const Vec3 ei = s.q[b.i] * b.a, ej = s.q[b.j] * b.a;
    k.phi_i = k.n.cross(ei);
    k.phi_j = k.n.cross(ej);
    k.kb = b.two_ei / k.len;
    k.mi = -k.kb * (2.0 * k.phi_i + k.phi_j);
    k.mj = -k.kb * (k.phi_i + 2.0 * k.phi_j);

    // Twist: rotation of j relative to i about the axis (both ends start with the
    // identity orientation, so the rest relative rotation is the identity).
    const Quat rel = s.q[b.j] * s.q[b.i].conjugate();
    const Vec3 rv = (rel.w() < 0 ? -2.0 : 2.0) * rel.vec(); // small-angle rotation vector
    k.psi = rv.dot(k.n);
    k.torsion = b.gj / k.len * k.psi;
    return k;
}

struct Section {
    double area, inertia, polar;
};
inline Section section(double rb) {
    const double r2 = rb * rb;
    const double inertia = 0.25 * kPi * r2 * r2;
    return {kPi * r2, inertia, 2.0 * inertia};
}

struct Stress {
    double sigma, tau, von_mises;
};
[[gnu::always_inline]] inline Stress stress(const Kinematics& k, double rb) {
    const Section c = section(rb);
    const double bend = std::sqrt(std::max(k.mi.squaredNorm(), k.mj.squaredNorm()));
    const double sigma = k.axial / c.area + bend * rb / c.inertia;
    const double tau = std::abs(k.torsion) * rb / c.polar;
    return {sigma, tau, std::sqrt(sigma * sigma + 3.0 * tau * tau)};
}
} // namespace

CohesiveBeams::CohesiveBeams(const core::BeamStore& beams, const core::ElementStore& elements,
                             const BeamSection& section)
    : i_(beams.i), j_(beams.j) {
    const auto nb = static_cast<size_t>(beams.size());
    hot_.resize(nb);
    load_.assign(nb, Load{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
    rb_.resize(nb);
    e_.resize(nb);
    nu_.assign(nb, section.poisson);
    strength_.assign(nb, kInf);
    break_time_.assign(nb, -1.0);
    broken_.assign(nb, 0);
    for (size_t k = 0; k < nb; ++k) {
        Hot& b = hot_[k];
        b.i = i_[k];
        b.j = j_[k];
        b.l0 = beams.length0[k];
        rb_[k] = section.radius_ratio * 0.5 * (elements.radius[b.i] + elements.radius[b.j]);
        // Elements start with the identity orientation: one rest direction for both.
        b.a = (elements.position[b.j] - elements.position[b.i]).normalized();
    }
    for (Index k = 0; k < size(); ++k)
        set_youngs_modulus(k, section.youngs_modulus);
    inc_ = core::build_incidence(i_, j_, elements.size());
    gather_.resize(inc_.beam.size());
    for (Index e = 0; e < elements.size(); ++e)
        for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
            const Index k = inc_.beam[p];
            gather_[p] = 2 * k + (j_[k] == e ? 1 : 0);
        }
}

void CohesiveBeams::set_youngs_modulus(Index k, double e) {
    const Section c = section(rb_[k]);
    const double g = e / (2.0 * (1.0 + nu_[k]));
    Hot& b = hot_[k];
    e_[k] = e;
    b.ea = e * c.area;
    b.two_ei = 2.0 * e * c.inertia;
    b.gj = g * c.polar;
}

void CohesiveBeams::set_strength(Index k, double s) {
    breakable_ += (std::isfinite(s) ? 1 : 0) - (std::isfinite(strength_[k]) ? 1 : 0);
    strength_[k] = s;
}

// One parallel region: each thread computes its block of beams, waits for the
// others (the loop's barrier), then sums the beams of its block of elements.
template <bool kCheckStrength> void CohesiveBeams::forces(ElementState& s) {
    const Index nb = size(), n = s.size();
    if (kCheckStrength) {
        over_.resize(static_cast<size_t>(omp_get_max_threads()));
        for (auto& over : over_)
            over.clear(); // keeps the capacity: no allocation per step
    }
#pragma omp parallel
    {
        // Static schedule: thread t takes the t-th block of beams, so the per-thread
        // lists joined in thread order are in increasing beam index.
        std::vector<Index>* over =
            kCheckStrength ? &over_[static_cast<size_t>(omp_get_thread_num())] : nullptr;
#pragma omp for schedule(static)
        for (Index k = 0; k < nb; ++k) {
            if (broken_[k]) continue;
            const Hot& b = hot_[k];
            const Kinematics m = kinematics(b, s);
            Load& l = load_[k];
            l.fj = -m.axial * m.n + m.d.cross(m.mi + m.mj) / (m.len * m.len);
            l.mi = m.mi + m.torsion * m.n;
            l.mj = m.mj - m.torsion * m.n;
            if constexpr (kCheckStrength)
                if (stress(m, rb_[k]).von_mises > strength_[k]) over->push_back(k);
        }
#pragma omp for schedule(static)
        for (Index e = 0; e < n; ++e) {
            Vec3 f = Vec3::Zero(), t = Vec3::Zero();
            for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
                const Index g = gather_[p];
                const Load& l = load_[g >> 1];
                if (g & 1) {
                    f += l.fj;
                    t += l.mj;
                } else {
                    f -= l.fj;
                    t += l.mi;
                }
            }
            s.f[e] += f;
            s.torque[e] += t;
        }
    }
}

void CohesiveBeams::add_forces(ElementState& s) {
    if (breakable_ > 0)
        forces<true>(s);
    else
        forces<false>(s);
}

std::vector<Index> CohesiveBeams::apply_failure(double time) {
    std::vector<Index> now;
    for (auto& over : over_) {
        for (const Index k : over) {
            if (broken_[k]) continue;
            broken_[k] = 1;
            break_time_[k] = time;
            clear(k);
            now.push_back(k);
        }
        over.clear();
    }
    return now;
}

void CohesiveBeams::clear(Index k) {
    load_[k] = Load{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    if (!sigma_vm_.empty()) sigma_vm_[k] = sigma_[k] = tau_[k] = 0.0;
}

double CohesiveBeams::strain_energy(const ElementState& s) const {
    double total = 0.0;
    for (Index k = 0; k < size(); ++k) {
        if (broken_[k]) continue;
        const Hot& b = hot_[k];
        const Kinematics m = kinematics(b, s);
        // Strain energy of the clamped-clamped beam for these end rotations.
        total += 0.5 * m.axial * m.axial * b.l0 / b.ea +
                 m.kb * (m.phi_i.squaredNorm() + m.phi_i.dot(m.phi_j) + m.phi_j.squaredNorm()) +
                 0.5 * b.gj / m.len * m.psi * m.psi;
    }
    return total;
}

void CohesiveBeams::update_stress(const ElementState& s) {
    const Index nb = size();
    sigma_vm_.resize(hot_.size());
    sigma_.resize(hot_.size());
    tau_.resize(hot_.size());
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < nb; ++k) {
        if (broken_[k]) {
            sigma_vm_[k] = sigma_[k] = tau_[k] = 0.0;
            continue;
        }
        const Stress st = stress(kinematics(hot_[k], s), rb_[k]);
        sigma_[k] = st.sigma;
        tau_[k] = st.tau;
        sigma_vm_[k] = st.von_mises;
    }
}

void CohesiveBeams::restore_failure(std::vector<unsigned char> broken,
                                    std::vector<double> break_time) {
    if (broken.size() != broken_.size() || break_time.size() != break_time_.size())
        throw std::invalid_argument("restore_failure: wrong number of beams");
    // In place: the thermal network holds a view of broken_.
    std::copy(broken.begin(), broken.end(), broken_.begin());
    break_time_ = std::move(break_time);
    for (auto& over : over_)
        over.clear();
    for (Index k = 0; k < size(); ++k)
        if (broken_[k]) clear(k);
}

namespace {
template <class T> std::size_t bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}
} // namespace

std::size_t CohesiveBeams::memory_bytes() const {
    std::size_t n = bytes(hot_) + bytes(load_) + bytes(i_) + bytes(j_) + bytes(rb_) + bytes(e_) +
                    bytes(nu_) + bytes(strength_) + bytes(break_time_) + bytes(sigma_vm_) +
                    bytes(sigma_) + bytes(tau_) + bytes(broken_) + bytes(gather_) +
                    bytes(inc_.offset) + bytes(inc_.beam);
    for (const auto& over : over_)
        n += bytes(over);
    return n;
}

CohesiveBeams::Stiffness CohesiveBeams::stiffness(Index k) const {
    const double l = hot_[k].l0, e = e_[k];
    const Section c = section(rb_[k]);
    const double area = c.area, inertia = c.inertia;
    const double g = e / (2.0 * (1.0 + nu_[k]));
    return {e * area / l,
            12.0 * e * inertia / (l * l * l),
            6.0 * e * inertia / (l * l),
            4.0 * e * inertia / l,
            2.0 * e * inertia / l,
            g * 2.0 * inertia / l};
}

} // namespace abrade::mechanics
