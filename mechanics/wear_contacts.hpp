#pragma once
// Contacts of the wear scene: every element against the workpiece planes,
// and element pairs not joined by an intact beam, found by a neighbour list
// rebuilt only when some element has moved more than half the skin. Forces are
// gathered per element over its own full neighbour row (fixed order: the result
// does not depend on the thread count).
#include "core/incidence.hpp"
#include "core/neighbour_grid.hpp"
#include "core/state_io.hpp"
#include "core/thread_shares.hpp"
#include "mechanics/cohesive_beams.hpp"
#include "mechanics/contact_laws.hpp"

#include <vector>

namespace abrade::mechanics {

class WearContacts final : public core::StateOwner {
  public:
    WearContacts(std::vector<double> radius, ContactLaws laws);
    /// Adds contact forces into s.f (and torques, none for these central laws).
    /// third: 1 for third-body elements. beams: to skip bonded pairs (may be null).
    void add_forces(ElementState& s, const std::vector<unsigned char>& third,
                    const CohesiveBeams* beams);
    /// Normal force of each element on the workpiece at the last add_forces (N).
    const std::vector<double>& plane_normal_force() const { return plane_fn_; }
    /// Power of the friction the planes apply to each element at the last add_forces,
    /// |F_t| times the plane's speed (W).
    const std::vector<double>& plane_friction_power() const { return plane_fp_; }
    Index touching() const;
    /// The contact patch: sum of pi R_i^2 over the elements touching a plane (m2).
    double touching_area() const;
    /// Each plane's total normal force on the elements in state s (N), as the kernel
    /// computes it; empty without plane contact.
    std::vector<double> plane_forces(const ElementState& s) const;
    /// Pairs in contact now that no intact beam joins (i < j), with their overlap (m)
    /// and effective radius (m), in list order.
    struct Touch {
        Index i, j;
        double overlap, r_eff;
    };
    std::vector<Touch> touching_pairs(const ElementState& s, const CohesiveBeams* beams) const;
    const ContactLaws& laws() const { return laws_; }
    /// Friction against the planes on or off (off while the body settles).
    void set_friction(bool on) { friction_on_ = on; }
    /// Elastic energy in the contacts now (1/2 k overlap^2 over overlapping pairs not
    /// bonded by an intact beam, and against the plane): a packing's small overlaps
    /// hold some, which the energy watch counts as available.
    double elastic_energy(const ElementState& s, const CohesiveBeams* beams);
    /// The same against the list as it stands (valid after add_forces at these
    /// positions): leaves the list, and so the run, untouched.
    double stored_energy(const ElementState& s, const CohesiveBeams* beams) const;
    long rebuilds() const { return rebuilds_; }
    /// Splits the next calls' elements over shares.size() threads in these shares
    /// (they then adapt to the threads' speeds), for the test that the split does
    /// not change a bit of the forces.
    void set_thread_shares(const std::vector<double>& shares);
    const core::ThreadShares& thread_shares() const { return shares_; }
    /// Positions at the last list rebuild; a restart rebuilds the same list from them.
    const std::vector<Vec3>& positions_at_rebuild() const { return x_at_build_; }
    void restore_list(std::vector<Vec3> x_at_build, long rebuilds, const CohesiveBeams* beams);
    /// Checkpoint: the list's reference positions and the rebuild count. restore()
    /// rebuilds the list against the beams set by set_restore_beams (restored first).
    std::string state_group() const override { return "contacts"; }
    void save(core::StateWriter& out) const override;
    void restore(const core::StateReader& in) override;
    void set_restore_beams(const CohesiveBeams* beams) { restore_beams_ = beams; }

  private:
    /// The beam joining i and j (intact or broken), or -1.
    Index beam_between(Index i, Index j, const CohesiveBeams* beams) const;
    void maybe_rebuild(const ElementState& s, const CohesiveBeams* beams);
    /// The list rebuilt from the positions in s, which it is then measured against.
    void renew_list(const ElementState& s, const CohesiveBeams* beams);
    /// Whether an element that moved this far (squared, m^2) since the list was built
    /// may have left it: half the skin (which covers the adhesion range too).
    bool past_half_skin(double moved_squared) const { return 4.0 * moved_squared > skin_ * skin_; }
    /// Centre distance at which the pair (i, j) of list entry p touches, or -1 when an
    /// intact beam joins them. A pair whose beam broke touches at its packed distance
    /// when that was shorter than R_i + R_j: the packing's small overlaps are not
    /// stored energy, and must not kick the pair apart when the beam goes.
    double contact_reach(Index i, Index j, Index p, const CohesiveBeams* beams) const;
    void rebuild(const std::vector<Vec3>& x, const CohesiveBeams* beams);
    /// Plane and pair forces on element i (sets plane_fn_[i]).
    Vec3 force_on(const ElementState& s, Index i, const std::vector<unsigned char>& third,
                  const CohesiveBeams* beams);

    std::vector<double> radius_;
    ContactLaws laws_;
    bool pairs_;              ///< laws_.pairs, read on every call
    bool friction_on_ = true; ///< set_friction
    std::vector<double> plane_fn_, plane_fp_;
    core::NeighbourList list_;
    /// Per list entry, the beam joining the pair or -1: found once per rebuild, so
    /// the force loop does not search the incidence of every pair every step.
    std::vector<Index> entry_beam_;
    std::vector<Vec3> x_at_build_;
    double skin_ = 0.0;
    long rebuilds_ = 0;
    core::ThreadShares shares_;      ///< the force loop's split of the elements over threads
    std::vector<double> worst_;      ///< per share: largest squared move since the list was built
    std::vector<double> check_time_; ///< per share: seconds of that check in this call
    const CohesiveBeams* restore_beams_ = nullptr;
};

} // namespace abrade::mechanics
