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
// The Coulomb-Mohr criterion (a brittle material, compression stronger than tension)
// instead reads both extreme fibres, s = N/A +- |M| r_b / I with the same tau: their
// principal stresses sigma_1,3 = s/2 +- sqrt(s^2/4 + tau^2) and the equivalent
// tensile stress sigma_1 - sigma_3 / m, m = sigma_c / sigma_t; the larger of the two
// fibres' is compared with the beam's (tensile) strength. The axial Coulomb-Mohr
// criterion applies the same envelope to the section as a whole, s = N/A and tau =
// |V|/A + |M_t| r_b / J, the bending moments left out (as a contact bond's normal
// and shear strengths do).
// The element-stress criterion reads the continuum's stress rather than the beam's:
// each element's stress is the virial of its beams, sigma_e = (1 / V_e) sum over its
// beams of 1/2 sym(-F_j (x) d) (V_e its share of the body's volume), averaged by volume
// over the element and its bonded neighbours (one element's virial swings with the
// force chains through it); a beam's is the mean of its two ends' averages, and the
// Coulomb-Mohr envelope sigma_1 - sigma_3 / m of its principal stresses is compared
// with its strength (after Andre et al. 2013, who break cohesive beams by an
// element's equivalent stress, and Celigueta et al. 2020, whose contacts read the
// stress tensors of the neighbouring particles). A lattice's beams stretch laterally
// under compression, so a criterion on the beam alone cannot reach a brittle solid's
// compressive strength (measured: docs/validation.md); the element's stress tensor
// sees the compression.
#include "core/beam_store.hpp"
#include "core/element_store.hpp"
#include "core/incidence.hpp"
#include "core/state_io.hpp"
#include "core/thread_shares.hpp"
#include "mechanics/element_state.hpp"

#include <array>
#include <stdexcept>
#include <vector>

namespace abrade::mechanics {

/// A symmetric 3 x 3 tensor: xx, yy, zz, yz, xz, xy.
using Sym3 = std::array<double, 6>;

/// What a beam's stress is compared with its strength by (MODEL.md section 2).
enum class FailureCriterion { VonMises, CoulombMohr, AxialCoulombMohr, ElementStress };

struct BeamSection {
    double radius_ratio = 0.445; ///< r_mu: r_b = r_mu (R_i + R_j) / 2
    double youngs_modulus = 4015e9;
    double poisson = 0.3;
};

class CohesiveBeams final : public core::StateOwner {
  public:
    CohesiveBeams(const core::BeamStore& beams, const core::ElementStore& elements,
                  const BeamSection& section);

    Index size() const { return static_cast<Index>(hot_.size()); }
    /// Adds beam forces and torques into s.f and s.torque (which the caller set).
    /// Per-beam results go to per-beam arrays in parallel; each element then sums its
    /// own beams in a fixed order (increasing beam index), so the result does not
    /// depend on the thread count.
    /// When some beam has a finite strength, it also notes the intact beams whose von
    /// Mises stress now exceeds their strength, for apply_failure.
    void add_forces(ElementState& s);
    /// add_forces in parts, for a caller's own parallel region (a step's): begin_forces
    /// before the region returns the slots; slot_forces(s, slot) once for each slot,
    /// on any thread, after every position and orientation is final; end_forces
    /// after the region. The same sums in the same order as add_forces.
    int begin_forces();
    void slot_forces(ElementState& s, int slot);
    void end_forces(const ElementState& s);
    /// Breaks the beams the last add_forces found over their strength (a strength
    /// set after that call counts from the next one); returns them in increasing
    /// index.
    std::vector<Index> apply_failure(double time);
    /// Breaks every intact beam with an end flagged in `ends` (an element that melted);
    /// returns them, sorted.
    std::vector<Index> break_beams_of(const std::vector<unsigned char>& ends, double time);
    /// Forgets the beams add_forces found over their strength (while failure is off:
    /// settling), so apply_failure breaks only what the next forces find.
    void forget_overloads() {
        for (auto& over : over_)
            over.clear();
    }

    /// Elastic energy stored in the intact beams in state s (computed on demand).
    double strain_energy(const ElementState& s) const;
    /// Fills von_mises(), normal_stress() and shear_stress() for state s; broken
    /// beams read zero. Only outputs ask for them, so the force kernel never
    /// stores them and a run that publishes no stress never allocates them.
    void update_stress(const ElementState& s);
    const std::vector<double>& von_mises() const { return sigma_vm_; }
    const std::vector<double>& normal_stress() const { return sigma_; }
    const std::vector<double>& shear_stress() const { return tau_; }

    void set_youngs_modulus(Index k, double e);
    void set_strength(Index k, double s);
    /// How stress meets strength: von Mises (the paper), or Coulomb-Mohr with the
    /// compressive strength `compressive_ratio` times the tensile one (the strength).
    void set_failure_criterion(FailureCriterion c, double compressive_ratio);
    /// The element-stress criterion (header), with each element's share of the body's
    /// volume (the virial's V_e); the only criterion that allocates per element.
    /// `rings` volume means in turn (1: an element and its bonded neighbours; 2: theirs
    /// again, reaching the neighbours' neighbours; ...).
    void set_element_stress_criterion(double compressive_ratio, std::vector<double> volumes,
                                      int rings = 1);
    /// Each element's stress tensor (xx, yy, zz, yz, xz, xy; Pa, tension > 0) of the
    /// last add_forces or update_stress, for the element-stress criterion: its own
    /// virial, and the volume mean over it and its bonded neighbours (what it reads).
    const std::vector<Sym3>& element_stress() const { return element_stress_; }
    const std::vector<Sym3>& neighbourhood_stress() const { return neighbourhood_stress_; }
    FailureCriterion criterion() const { return criterion_; }
    /// The stress a beam's strength is compared with, of the last update_stress.
    const std::vector<double>& equivalent_stress() const {
        return criterion_ == FailureCriterion::VonMises ? sigma_vm_ : sigma_eq_;
    }
    /// Beam k's free length now, m (effect thermal_expansion; the packed length at start).
    void set_rest_length(Index k, double l0) { hot_[k].l0 = l0; }
    /// The element-stress criterion with a ratio m per beam (effect ductile_transition:
    /// it follows the beam's temperature, set by set_compressive_ratio; each element's
    /// screening takes the largest ratio of its own beams). Allocates one value per beam.
    void set_ratio_per_beam();
    void set_compressive_ratio(Index k, double m) {
        if (!(m >= 1.0))
            throw std::invalid_argument("the compressive strength ratio must be at least 1");
        inverse_ratio_beam_[k] = 1.0 / m;
    }
    /// For a restart: the failure state as a checkpoint holds it.
    void restore_failure(std::vector<unsigned char> broken, std::vector<double> break_time);
    /// Checkpoint: failure state, and the E_mu, strength and rest length the
    /// temperatures gave.
    std::string state_group() const override { return "beams"; }
    void save(core::StateWriter& out) const override;
    void restore(const core::StateReader& in) override;

    const std::vector<double>& youngs_modulus() const { return e_; }
    const std::vector<double>& strength() const { return strength_; }

    const std::vector<Index>& first() const { return i_; }
    const std::vector<Index>& second() const { return j_; }
    const std::vector<unsigned char>& broken() const { return broken_; }
    /// Changes whenever some beam breaks or the broken flags are restored: a reader
    /// that caches which pairs the beams join knows when to look again.
    long broken_version() const { return broken_version_; }
    const std::vector<double>& break_time() const { return break_time_; }
    double section_radius(Index k) const { return rb_[k]; }
    double rest_length(Index k) const { return hot_[k].l0; }
    /// Largest axial and bending stiffness of beam k, for the time-step estimate.
    struct Stiffness {
        double axial, shear, coupling, bending, bending_far, torsion;
    };
    Stiffness stiffness(Index k) const;
    /// Beams of each element, in increasing beam index.
    const core::Incidence& incidence() const { return inc_; }
    /// Bytes held by the arrays of this object (capacities), for the memory figures.
    std::size_t memory_bytes() const;
    /// Computes the loads one beam at a time only (no four-at-a-time path), for the
    /// test that both paths agree bit for bit.
    void set_one_at_a_time(bool on) { one_at_a_time_ = on; }
    /// Splits the next calls' beams over shares.size() threads in these shares of
    /// the beam ends (they then adapt to the threads' speeds), for the test that the
    /// split does not change a bit of the forces.
    void set_thread_shares(const std::vector<double>& shares);
    const core::ThreadShares& thread_shares() const { return shares_; }
    /// Per-beam force on the second end and moments on both ends, of the last
    /// add_forces (for that test).
    Vec3 load_on_second(Index k) const { return load_[k].fj; }
    Vec3 moment_on_first(Index k) const { return load_[k].mi; }
    Vec3 moment_on_second(Index k) const { return load_[k].mj; }

    /// Where each thread's elements begin in the kernel's split, and the element
    /// count last (threads + 1 entries; empty before the first call), into out.
    void element_ranges(std::vector<Index>& out) const;

  private:
    /// What the force kernel reads of a beam, in one 64-byte line: the ends, the
    /// rest length, the axial, bending and torsional stiffness factors (E A, 2 E I,
    /// G J: set_youngs_modulus keeps them) and the rest direction.
    struct alignas(64) Hot {
        Index i, j;
        double l0, ea, two_ei, gj;
        double a[3]; ///< rest direction in both ends' frames (both start at identity)
    };
    /// What it writes: the force on j and the moments on i and j.
    struct Load {
        Vec3 fj, mi, mj;
    };
    /// Whether the forces note the beams over their strength as they go (von Mises
    /// and the criteria on a beam's own stress), not afterwards (element stress).
    bool checks_as_it_goes() const {
        return breakable_ > 0 && criterion_ != FailureCriterion::ElementStress;
    }
    template <bool kCheckStrength> void slot_work(ElementState& s, int slot);
    /// The loads of beam k into *out, and of beams k0 .. k0 + 3 at once into out[0..3]
    /// (AVX2 where the build has it); beams over their strength go to *over.
    template <bool kCheckStrength>
    void loads_of_one(const ElementState& s, Index k, Load* out, std::vector<Index>* over);
    template <bool kCheckStrength>
    void loads_of_four(const ElementState& s, Index k0, Load* out, std::vector<Index>* over);
    /// The loads of the intact beams in list[0 .. n), four at a time where four
    /// consecutive beams are; out(m) is where list[m]'s load goes.
    template <bool kCheckStrength, class Out>
    void loads_of_list(const ElementState& s, const Index* list, Index n, Out out,
                       std::vector<Index>* over);

    /// How add_forces splits the work over `threads` slots, so that no slot waits for
    /// another: each slot owns a range of elements (its share of the beam ends, from
    /// shares_, which follows the threads' measured speeds), cut into chunks of about
    /// kChunkIncidences beam ends that are computed and then summed while their loads
    /// are still in cache. A beam is computed in the chunk of its lower element; a
    /// slot that also needs a beam owned by an earlier slot (its halo) computes it
    /// again into its own buffer, the same operations on the same inputs, so every
    /// element sums the same values in the same order on any thread count.
    struct Schedule {
        int threads = 0;
        std::vector<Index> slot_chunk;    ///< slot s: chunks [slot_chunk[s], slot_chunk[s+1])
        std::vector<Index> chunk_element; ///< chunk c: elements [chunk_element[c], ... [c+1])
        std::vector<Index> chunk_beam;    ///< chunk c: compute[chunk_beam[c] .. [c+1])
        std::vector<Index> compute;       ///< beams each chunk computes, increasing in a chunk
        std::vector<Index> slot_halo;     ///< slot s: halo[slot_halo[s] .. [s+1])
        std::vector<Index> halo;          ///< beams each slot computes again, increasing
        /// Per beam end, in the order of inc_: 4 x (beam, or halo position) + 2 if
        /// from the halo + 1 if the element is the beam's second end.
        std::vector<Index> gather;
    };
    static constexpr Index kChunkIncidences = 4096;
    void build_schedule(int threads);
    /// A broken beam carries nothing: its loads (kept at zero, so the gather needs no
    /// test) and stresses read zero.
    void clear(Index k);

    std::vector<Hot> hot_;
    std::vector<Load> load_;
    std::vector<Index> i_, j_; ///< ends, for callers (the kernel reads hot_)
    std::vector<double> rb_, e_, nu_, strength_, break_time_; ///< section radius, E_mu, ...
    std::vector<double> sigma_vm_, sigma_, tau_, sigma_eq_;   ///< only after update_stress
    mutable std::vector<double> energy_;                      ///< per beam, strain_energy's scratch
    FailureCriterion criterion_ = FailureCriterion::VonMises;
    double inverse_ratio_ = 1.0; ///< sigma_t / sigma_c, Coulomb-Mohr
    /// Per beam, with set_ratio_per_beam (inverse_ratio_ is then unused).
    std::vector<double> inverse_ratio_beam_;
    std::vector<unsigned char> broken_;
    long broken_version_ = 0;
    Index breakable_ = 0; ///< beams with a finite strength
    bool one_at_a_time_ = false;
    std::vector<std::vector<Index>> over_; ///< per slot: beams over strength
    /// The element-stress criterion: each element's stress from the current loads, then
    /// every intact breakable beam's equivalent stress against its strength into over_.
    void element_stresses(const ElementState& s);
    double element_equivalent(Index k) const;
    void find_element_overloads(const ElementState& s);
    /// One ring: the volume mean over each element and its bonded neighbours of the
    /// stresses whose volume-weighted values weighted_[ring % 2] holds; the last ring
    /// writes neighbourhood_stress_ and each element's screening bound (element_eq_),
    /// the others the next ring's weighted values.
    void neighbourhood_mean(int ring);
    std::vector<double> element_volume_; ///< only for the element-stress criterion
    std::vector<Sym3> element_stress_;
    std::vector<Sym3> neighbourhood_stress_; ///< volume mean over an element and its bonded
                                             ///< neighbours: what the criterion reads
    std::vector<double> element_eq_;         ///< sigma_1 - sigma_3 / m of that
    int rings_ = 1;                          ///< volume means in turn
    /// A ring's input times each element's volume (each product once, where every
    /// neighbour took it again), the two rings' in turn.
    std::vector<Sym3> weighted_[2];
    /// Each element's intact beams in the order of inc_ (the other end and the beam),
    /// and its volume with its bonded neighbours', as of broken_version_
    /// intact_version_: the rings walk these, not every beam end with its test.
    struct Bonded {
        Index other, beam;
    };
    std::vector<Index> intact_offset_;
    std::vector<Bonded> intact_;
    std::vector<double> neighbourhood_volume_;
    long intact_version_ = -1;
    bool refine_screen_ = true; ///< whether the screening bounds are refined (neighbourhood_mean)
    long screen_calls_ = 0;
    void list_intact();
    core::Incidence inc_;
    Schedule schedule_;
    core::ThreadShares shares_;   ///< each slot's share of the beam ends
    std::vector<Load> halo_load_; ///< loads of the halo beams, in the order of schedule_.halo
};

} // namespace abrade::mechanics
