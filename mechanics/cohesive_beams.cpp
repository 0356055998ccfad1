#include "mechanics/cohesive_beams.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace abrade::mechanics {

CohesiveBeams::CohesiveBeams(const core::BeamStore& beams, const core::ElementStore& elements,
                             const BeamSection& section)
    : i_(beams.i), j_(beams.j), l0_(beams.length0) {
    const auto nb = static_cast<size_t>(beams.size());
    rb_.resize(nb);
    e_.assign(nb, section.youngs_modulus);
    nu_.assign(nb, section.poisson);
    a_i_.resize(nb);
    a_j_.resize(nb);
    q0_.assign(nb, Quat::Identity());
    strength_.assign(nb, kInf);
    sigma_vm_.assign(nb, 0.0);
    sigma_.assign(nb, 0.0);
    tau_.assign(nb, 0.0);
    break_time_.assign(nb, -1.0);
    energy_.assign(nb, 0.0);
    broken_.assign(nb, 0);
    fj_.assign(nb, Vec3::Zero());
    mi_.assign(nb, Vec3::Zero());
    mj_.assign(nb, Vec3::Zero());
    for (size_t k = 0; k < nb; ++k) {
        rb_[k] = section.radius_ratio * 0.5 * (elements.radius[i_[k]] + elements.radius[j_[k]]);
        const Vec3 n0 = (elements.position[j_[k]] - elements.position[i_[k]]).normalized();
        a_i_[k] = n0; // elements start with identity orientation
        a_j_[k] = n0;
    }
    inc_ = core::build_incidence(i_, j_, elements.size());
}

void CohesiveBeams::add_forces(ElementState& s) {
    const Index nb = size();
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < nb; ++k) {
        if (broken_[k]) continue;
        const Index i = i_[k], j = j_[k];
        const Vec3 d = s.x[j] - s.x[i];
        const double len = d.norm();
        const Vec3 n = d / len;
        const double r = rb_[k], r2 = r * r;
        const double area = kPi * r2, inertia = 0.25 * kPi * r2 * r2, polar = 2.0 * inertia;
        const double e = e_[k], g = e / (2.0 * (1.0 + nu_[k]));
        const double strain = (len - l0_[k]) / l0_[k];
        const double axial = e * area * strain; // tension > 0

        const Vec3 ei = s.q[i] * a_i_[k], ej = s.q[j] * a_j_[k];
        const Vec3 phi_i = n.cross(ei), phi_j = n.cross(ej);
        const double kb = 2.0 * e * inertia / len;
        const Vec3 mi = -kb * (2.0 * phi_i + phi_j);
        const Vec3 mj = -kb * (phi_i + 2.0 * phi_j);

        // Twist: rotation of j relative to i about the axis, from the rest relative pose.
        const Quat rel = s.q[j] * q0_[k] * s.q[i].conjugate();
        const Vec3 rv = (rel.w() < 0 ? -2.0 : 2.0) * rel.vec(); // small-angle rotation vector
        const double psi = rv.dot(n);
        const double torsion = g * polar / len * psi;

        fj_[k] = -axial * n + d.cross(mi + mj) / (len * len);
        mi_[k] = mi + torsion * n;
        mj_[k] = mj - torsion * n;

        const double bend = std::max(mi.norm(), mj.norm());
        sigma_[k] = axial / area + bend * r / inertia;
        tau_[k] = std::abs(torsion) * r / polar;
        sigma_vm_[k] = std::sqrt(sigma_[k] * sigma_[k] + 3.0 * tau_[k] * tau_[k]);
        // Strain energy of the clamped-clamped beam for these end rotations.
        energy_[k] = 0.5 * axial * axial * l0_[k] / (e * area) +
                     kb * (phi_i.squaredNorm() + phi_i.dot(phi_j) + phi_j.squaredNorm()) +
                     0.5 * g * polar / len * psi * psi;
    }
    const Index n = s.size();
#pragma omp parallel for schedule(static)
    for (Index e = 0; e < n; ++e) {
        Vec3 f = Vec3::Zero(), t = Vec3::Zero();
        for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
            const Index k = inc_.beam[p];
            if (broken_[k]) continue;
            if (j_[k] == e) {
                f += fj_[k];
                t += mj_[k];
            } else {
                f -= fj_[k];
                t += mi_[k];
            }
        }
        s.f[e] += f;
        s.torque[e] += t;
    }
}

double CohesiveBeams::strain_energy() const {
    double total = 0.0;
    for (Index k = 0; k < size(); ++k)
        if (!broken_[k]) total += energy_[k];
    return total;
}

std::vector<Index> CohesiveBeams::apply_failure(double time) {
    std::vector<Index> now;
    for (Index k = 0; k < size(); ++k) {
        if (broken_[k] || !(sigma_vm_[k] > strength_[k])) continue;
        broken_[k] = 1;
        break_time_[k] = time;
        clear_stress(k);
        now.push_back(k);
    }
    return now;
}

void CohesiveBeams::restore_failure(std::vector<unsigned char> broken,
                                    std::vector<double> break_time) {
    if (broken.size() != broken_.size() || break_time.size() != break_time_.size())
        throw std::invalid_argument("restore_failure: wrong number of beams");
    // In place: the thermal network holds a view of broken_.
    std::copy(broken.begin(), broken.end(), broken_.begin());
    break_time_ = std::move(break_time);
    for (Index k = 0; k < size(); ++k)
        if (broken_[k]) clear_stress(k);
}

CohesiveBeams::Stiffness CohesiveBeams::stiffness(Index k) const {
    const double r = rb_[k], r2 = r * r, l = l0_[k];
    const double area = kPi * r2, inertia = 0.25 * kPi * r2 * r2;
    const double e = e_[k], g = e / (2.0 * (1.0 + nu_[k]));
    return {e * area / l,
            12.0 * e * inertia / (l * l * l),
            6.0 * e * inertia / (l * l),
            4.0 * e * inertia / l,
            2.0 * e * inertia / l,
            g * 2.0 * inertia / l};
}

} // namespace abrade::mechanics
