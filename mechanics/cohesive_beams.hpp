#pragma once
// Cohesive Euler-Bernoulli beams after Andre et al. (2012), both ends clamped to
// their element frames.
//
// Kinematics of beam k from element i to element j, d = x_j - x_i, L = |d|, n = d/L:
//  - each end keeps the rest direction of the beam in its own frame, a_i and a_j;
//    the clamped directions now are e_i = q_i a_i, e_j = q_j a_j;
//  - end rotations relative to the chord: phi_i = n x e_i, phi_j = n x e_j;
//  - twist: the component along n of the rotation vector of q_j q_i^-1 q0 (q0 the
//    relative rotation at rest).
// Forces (small strain, any rigid motion, so objective):
//  - axial    F_j = -E A (L - L0)/L0 n
//  - bending  M_i = -(2EI/L)(2 phi_i + phi_j),  M_j = -(2EI/L)(phi_i + 2 phi_j)
//  - shear    F_j += d x (M_i + M_j) / L^2   (balances the bending moments)
//  - torsion  M_j -= (G J / L) psi n,  M_i = -that
// F_i = -F_j, so linear and angular momentum are conserved to round-off.
// Stress (MODEL.md section 2): sigma = N/A + max(|M_i|, |M_j|) r_b / I,
// tau = |M_t| r_b / J, sigma_vm = sqrt(sigma^2 + 3 tau^2).
#include "core/beam_store.hpp"
#include "core/element_store.hpp"
#include "core/incidence.hpp"
#include "mechanics/element_state.hpp"

#include <vector>

namespace abrade::mechanics {

struct BeamSection {
    double radius_ratio = 0.445; ///< r_mu: r_b = r_mu (R_i + R_j) / 2
    double youngs_modulus = 4015e9;
    double poisson = 0.3;
};

class CohesiveBeams {
  public:
    CohesiveBeams(const core::BeamStore& beams, const core::ElementStore& elements,
                  const BeamSection& section);

    Index size() const { return static_cast<Index>(i_.size()); }
    /// Adds beam forces and torques into s.f and s.torque (which the caller zeroed).
    /// Per-beam results go to per-beam arrays in parallel; each element then sums its
    /// own beams in a fixed order, so the result does not depend on the thread count.
    void add_forces(ElementState& s);
    /// Elastic energy stored in the intact beams at the last add_forces.
    double strain_energy() const;
    /// Breaks every intact beam whose von Mises stress exceeds its strength; returns
    /// the beams that broke now, in increasing index. Strength +inf: unbreakable.
    std::vector<Index> apply_failure(double time);

    void set_youngs_modulus(Index k, double e) { e_[k] = e; }
    void set_strength(Index k, double s) { strength_[k] = s; }
    /// For a restart: the failure state as a checkpoint holds it.
    void restore_failure(std::vector<unsigned char> broken, std::vector<double> break_time);

    const std::vector<double>& youngs_modulus() const { return e_; }
    const std::vector<double>& strength() const { return strength_; }

    const std::vector<Index>& first() const { return i_; }
    const std::vector<Index>& second() const { return j_; }
    const std::vector<double>& von_mises() const { return sigma_vm_; }
    const std::vector<double>& normal_stress() const { return sigma_; }
    const std::vector<double>& shear_stress() const { return tau_; }
    const std::vector<unsigned char>& broken() const { return broken_; }
    const std::vector<double>& break_time() const { return break_time_; }
    double section_radius(Index k) const { return rb_[k]; }
    double rest_length(Index k) const { return l0_[k]; }
    /// Largest axial and bending stiffness of beam k, for the time-step estimate.
    struct Stiffness {
        double axial, shear, coupling, bending, bending_far, torsion;
    };
    Stiffness stiffness(Index k) const;
    /// Beams of each element, in increasing beam index.
    const core::Incidence& incidence() const { return inc_; }

  private:
    /// A broken beam carries nothing: its stresses and energy read zero.
    void clear_stress(Index k) { sigma_vm_[k] = sigma_[k] = tau_[k] = energy_[k] = 0.0; }
    std::vector<Index> i_, j_;
    std::vector<double> l0_, rb_, e_, nu_;
    std::vector<Vec3> a_i_, a_j_; ///< rest direction in each end's frame
    std::vector<Quat> q0_;        ///< rest relative rotation q_j^-1 q_i (identity for a new body)
    std::vector<double> strength_, sigma_vm_, sigma_, tau_, break_time_, energy_;
    std::vector<unsigned char> broken_;
    std::vector<Vec3> fj_, mi_, mj_; ///< per-beam force on j, moments on i and j
    core::Incidence inc_;
};

} // namespace abrade::mechanics
