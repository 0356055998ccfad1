#pragma once
// Contacts of the wear scene: every element against the workpiece planes,
// and element pairs not joined by an intact beam, found by a neighbour list
// rebuilt only when some element has moved more than half the skin. Each pair is
// evaluated once, by its lower element, and added straight to both elements, as
// LAMMPS's half lists do: taken in increasing lower element, every element receives
// its terms in its own sorted row's order, so each sum is the one a gather over the
// row makes (fixed order: the result does not depend on the thread count). A pair
// whose two elements belong to different threads' ranges is evaluated by the lower
// one's thread before the others start, into a per-pair buffer; the upper one's
// thread adds it first. A pair's terms on its upper element are the exact negations
// of those on the lower, so this sums, bit for bit, what evaluating each pair from
// both sides did.
#include "core/incidence.hpp"
#include "core/neighbour_grid.hpp"
#include "core/state_io.hpp"
#include "core/thread_shares.hpp"
#include "mechanics/cohesive_beams.hpp"
#include "mechanics/contact_laws.hpp"
#include "mechanics/pair_friction_kernel.hpp"

#include <functional>
#include <vector>

namespace abrade::mechanics {

class WearContacts final : public core::StateOwner {
  public:
    WearContacts(std::vector<double> radius, ContactLaws laws);
    /// Work on each thread's own elements [from, to) just before the forces (the
    /// integrator's kick and drift) and just after them (its second kick), inside the
    /// kernel's parallel region: one region a step instead of three. Each thread's
    /// elements receive all their terms from that thread, so `after` needs no
    /// barrier; `before` must leave every element's position final before the
    /// pairs are read.
    /// middle, when set, runs once for each slot 0 .. threads - 1 (on some thread)
    /// after a barrier that follows `before` on every thread, so it may read any
    /// element's position (the beams' forces: CohesiveBeams::slot_forces), and before
    /// the contacts add their terms (a barrier again). align: each thread's elements
    /// begin at a multiple of it (4 where `before` turns orientations in blocks).
    struct RangeWork {
        std::function<void(Index, Index)> before, after;
        std::function<void(int)> middle = {};
        Index align = 1;
    };
    /// Adds contact forces into s.f (and torques, from pair friction only).
    /// third: 1 for third-body elements. beams: to skip bonded pairs (may be null).
    /// work: run around the forces on each thread's elements (may be null).
    void add_forces(ElementState& s, const std::vector<unsigned char>& third,
                    const CohesiveBeams* beams, const RangeWork* work = nullptr);
    /// Normal force of each element on the workpiece at the last add_forces (N).
    const std::vector<double>& plane_normal_force() const { return plane_fn_; }
    /// Power of the friction the planes apply to each element at the last add_forces,
    /// |F_t| times the plane's speed (W).
    const std::vector<double>& plane_friction_power() const { return plane_fp_; }
    Index touching() const;
    /// The contact patch: sum of pi R_i^2 over the elements touching a plane (m2).
    double touching_area() const;
    /// The elements' radii (m).
    const std::vector<double>& radii() const { return radius_; }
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
    /// The step pair friction's shear displacement advances by (s).
    void set_time_step(double dt) { dt_ = dt; }
    /// Pairs whose friction spring is stretched now, with its stretch (m), lower
    /// element first, in list order (empty without pair friction).
    struct Shear {
        Index i, j;
        Vec3 stretch;
    };
    std::vector<Shear> shears() const;
    /// Elastic energy in the contacts now (1/2 k overlap^2 over overlapping pairs not
    /// bonded by an intact beam, and against the plane): a packing's small overlaps
    /// hold some, which the energy watch counts as available.
    double elastic_energy(const ElementState& s, const CohesiveBeams* beams);
    /// The same against the list as it stands (valid after add_forces at these
    /// positions): leaves the list, and so the run, untouched.
    double stored_energy(const ElementState& s, const CohesiveBeams* beams) const;
    /// The stored energy and, in the same pass, the deepest overlap: over the smaller
    /// radius for a pair, over the element's against a plane (j = -1). A linear contact
    /// is meant for overlaps small against that; at 1 an element's centre has reached
    /// the plane or the other element's surface.
    struct Stored {
        double energy = 0.0, depth = 0.0;
        Index i = -1, j = -1;
    };
    Stored stored(const ElementState& s, const CohesiveBeams* beams) const;
    long rebuilds() const { return rebuilds_; }
    /// Pair friction's near pairs (below), on by default: off, every candidate goes
    /// through the distance filter each call (the same bits; for tests and
    /// benchmarks). How often the near pairs were found.
    void set_near_pairs(bool on) { near_allowed_ = on; }
    long near_finds() const { return near_finds_; }
    /// Splits the next calls' elements over shares.size() threads in these shares
    /// (they then adapt to the threads' speeds), for the test that the split does
    /// not change a bit of the forces.
    void set_thread_shares(const std::vector<double>& shares);
    const core::ThreadShares& thread_shares() const { return shares_; }
    /// Where each thread's elements begin in the force loop's split, and the element
    /// count last (threads + 1 entries; empty before the first call), into out.
    void element_ranges(std::vector<Index>& out) const;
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
    /// The cost of elements [0, i) in the force loop: their list rows and the plane.
    double row_cost(Index i) const {
        return pairs_ ? static_cast<double>(list_.offset[i] + i) : static_cast<double>(i);
    }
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
    /// A pair's terms on its lower element: fn n_ij (with pair friction, fn n_ij - F_t),
    /// the kinetic friction, the adhesion pull, and the arm over R times n_ij x F_t
    /// (times R, each element's torque); which are present: bits kNormal...
    struct PairTerms {
        Vec3 normal = Vec3::Zero(), tangential = Vec3::Zero(), adhesion = Vec3::Zero(),
             moment = Vec3::Zero();
    };
    /// Plane forces on element i (sets plane_fn_[i] and plane_fp_[i]).
    Vec3 plane_force(const ElementState& s, Index i, const std::vector<unsigned char>& third);
    /// Evaluates the pair of lower candidate c of element i (advancing its friction
    /// spring) into t; returns which terms are present.
    unsigned char pair_terms(const ElementState& s, Index i, Index c,
                             const std::vector<unsigned char>& third, const CohesiveBeams* beams,
                             PairTerms& t);
    /// The kernel's two passes over elements [a, b): the plane forces, and the pairs
    /// whose upper element lies past b into the buffers; then every pair's terms added
    /// in each element's row order, from the buffers for pairs crossing a or b.
    void first_pass(const ElementState& s, Index a, Index b,
                    const std::vector<unsigned char>& third, const CohesiveBeams* beams);
    void second_pass(ElementState& s, Index a, Index b, const std::vector<unsigned char>& third,
                     const CohesiveBeams* beams);
    /// Where each pair's buffers sit and where its friction history goes after a
    /// rebuild (from the rows' order), for the list just built.
    void index_pairs(const core::NeighbourList& old, std::vector<Vec3> old_shear);

    std::vector<double> radius_;
    ContactLaws laws_;
    bool pairs_;              ///< laws_.pairs, read on every call
    bool friction_on_ = true; ///< set_friction
    std::vector<double> plane_fn_, plane_fp_;
    core::NeighbourList list_;
    /// Per list entry, the beam joining the pair or -1: found once per rebuild, so
    /// the force loop does not search the incidence of every pair every step.
    std::vector<Index> entry_beam_;
    /// Per list entry p = (i, j): the entry (j, i) in j's row; and per row, its first
    /// entry with j > i (rows are sorted): the pairs i evaluates.
    std::vector<Index> mirror_, upper_;
    /// Per row, its entries no intact beam joins (the only ones that can touch), in
    /// row order: row i's are cand_[cand_offset_[i] .. cand_offset_[i + 1]), those
    /// with j > i from cand_upper_[i]. Found again after a rebuild and when beams
    /// break (broken_version), so a step skips the bonded pairs without reading them.
    std::vector<Index> cand_offset_, cand_upper_, cand_;
    long cand_version_ = -1;
    const CohesiveBeams* cand_beams_ = nullptr;
    void find_candidates(const ElementState& s, const CohesiveBeams* beams);
    /// Per candidate: the candidate of its pair's lower element (itself there), whose
    /// slot holds the pair's terms; and at a lower element's candidate the pair's
    /// constants: R_eff, reduced mass, and the dashpots 2 zeta sqrt(k m).
    std::vector<Index> cand_pair_;
    std::vector<Index> cand_j_; ///< per candidate, the other element of its pair
    struct PairConstants {
        double r_eff, mass, damping, damping_t;
    };
    std::vector<PairConstants> pair_;
    /// With pair friction, per lower candidate the law's constants (friction_block).
    std::vector<FrictionPair> friction_pair_;
    /// Up to eight pairs on their way to the law: the lanes, and bit k of sticky set when lane k's
    /// pair can pull (adhesion with a third-body element in it).
    struct FrictionBuffer {
        FrictionLanes lanes;
        unsigned sticky = 0;
    };
    /// Row i's candidates [c0, c1) into buf (those clearly apart let go of their
    /// springs and stay out), block(buf) each time it is full.
    template <class Block>
    void push_pairs(const ElementState& s, Index i, Index c0, Index c1,
                    const std::vector<unsigned char>& third, FrictionBuffer& buf, Block&& block);
    FrictionRow friction_row() const;
    /// One block through the law, emit(i, c, terms, t) per lane.
    template <class Emit>
    void friction_emit(const ElementState& s, const FrictionRow& row, const FrictionBuffer& buf,
                       Emit&& emit);
    /// A block whose pairs' terms go to both of their elements (the second pass).
    void add_block(ElementState& s, const FrictionRow& row, const FrictionBuffer& buf);
    /// The second pass's rows [a, b) with pair friction.
    void friction_rows(ElementState& s, Index a, Index b, const std::vector<unsigned char>& third);
    /// Pair friction's near pairs (a list within the list): per row i, the upper
    /// candidates that were within near_margin() of touching (of their adhesion range,
    /// with adhesion) when last found, in row order, at near_[cand_upper_[i]] .. +
    /// near_count_[i], each as the law's lane. A pair left out cannot touch (or
    /// pull) before some element has moved half the margin since (x_at_near_), so
    /// the law skips it without a look; its spring was let go when it was left out,
    /// as the law would have. Found again after that move and with the candidates.
    std::vector<FrictionLane> near_;
    std::vector<Index> near_count_;
    std::vector<Vec3> x_at_near_;
    std::vector<double> worst_near_; ///< per share: largest squared move since found
    bool near_valid_ = false;
    bool near_on_ = false; ///< this call takes the near pairs
    bool near_allowed_ = true;
    long near_finds_ = 0;
    double near_margin() const { return 0.25 * skin_; }
    bool past_half_margin(double moved_squared) const {
        return 4.0 * moved_squared > near_margin() * near_margin();
    }
    /// Rows [a, b)'s near pairs found from the positions in s, and a, b's positions
    /// kept to measure the move against.
    void find_near(const ElementState& s, Index a, Index b);
    /// Row i's near pairs with upper element below b (crossing: from b on) into buf
    /// (as push_pairs).
    template <class Block>
    void push_near(const ElementState& s, Index i, Index b, bool crossing,
                   const std::vector<unsigned char>& third, FrictionBuffer& buf, Block&& block);
    /// Per row, its first candidate in a later range (friction_rows).
    std::vector<Index> cross_;
    bool any_third_ = true; ///< a third-body element in this call (pair friction)
    /// Per candidate of a pair's lower element, the pair's terms (PairTerms) for the
    /// pairs that cross from one thread's elements to another's. Allocated for the laws
    /// the scene has.
    std::vector<unsigned char> term_;
    std::vector<Vec3> normal_term_, tangential_term_, adhesion_term_, moment_term_;
    /// Per element, the contact force summed so far in this call.
    std::vector<Vec3> fc_;
    std::vector<Vec3> shear_; ///< pair friction's spring stretch per pair (m)
    double dt_ = 0.0;
    std::vector<Vec3> x_at_build_;
    double skin_ = 0.0;
    long rebuilds_ = 0;
    core::ThreadShares shares_;      ///< the force loop's split of the elements over threads
    std::vector<double> worst_;      ///< per share: largest squared move since the list was built
    std::vector<double> check_time_; ///< per share: seconds of that check in this call
    const CohesiveBeams* restore_beams_ = nullptr;
};

} // namespace abrade::mechanics
