#pragma once
// The energy watch of an explicit mechanical run: every step, each number of the
// state is finite (caught in the step it appears, naming the field and the
// element); every 10 steps, the mechanical energy against the work of the loads.
// An explicit instability grows without bound, far past what the loads have done,
// and geometrically: either stops the run with NumericalError and a diagnosis.
#include "core/state_io.hpp"
#include "mechanics/cohesive_beams.hpp"
#include "mechanics/time_step.hpp"

#include <string>
#include <utility>

namespace abrade::mechanics {

class EnergyWatch final : public core::StateOwner {
  public:
    /// total_load: N, the loads' magnitude; length: m, a length scale of the body
    /// (the mean element radius) for the floor of the runaway test.
    EnergyWatch(double total_load, double length, double dt, CriticalStep critical)
        : total_load_(total_load), length_(length), dt_(dt), crit_(critical) {}
    /// What else changes the elastic energy without the watch booking it (for example
    /// "the beams' thermal expansion"): named in its diagnosis, which it may trip.
    void set_unbooked(std::string what) { unbooked_ = std::move(what); }
    /// Elastic energy the contacts hold at the start (a packing's overlaps).
    void set_stored_at_start(double e) { stored0_ = e; }
    double stored_at_start() const { return stored0_; }
    /// The largest kinetic over beam strain energy at the energy checks (0 before any
    /// strain): how far from quasi-static the run went.
    double kinetic_to_elastic_max() const { return ke_ratio_max_; }
    /// The grain apart from its third body, at an energy check: the kinetic energy of
    /// the elements not in the third body, the part of it in their centre of mass's
    /// motion, against the elastic energy the beams and contacts hold (J), and the
    /// third body's kinetic energy (J). A third body the workpiece drags along moves by
    /// design; the grain's own motion is what tells whether the scene is quasi-static.
    void note_grain(double kinetic, double rigid, double elastic, double third_kinetic);
    double grain_kinetic_to_elastic_max() const { return grain_ratio_max_; }
    /// The same without the centre of mass's motion: the grain's internal dynamics.
    double grain_internal_kinetic_to_elastic_max() const { return internal_ratio_max_; }
    double third_body_kinetic_max() const { return third_ke_max_; }
    /// The contacts' deepest overlap now, over the smaller radius (a plane: j = -1;
    /// WearContacts::stored), at an energy check. From kDepthLimit on the contact has
    /// no meaning left (an element's centre at the plane, or in another element): the
    /// run stops with NumericalError naming the element and what to change; from
    /// half of it stderr is warned once.
    void note_depth(double depth, Index i, Index j, long step, double t);
    static constexpr double kDepthLimit = 1.0;
    double contact_depth_max() const { return depth_max_; }
    /// The grain's two ratios, the largest since the last call (for a series row);
    /// they start again from zero.
    std::pair<double, double> take_grain_window();
    /// After the step's second kick; `check_energy` on every tenth step and the last.
    /// other_power: W put in by other means than the loads (prescribed motion).
    /// Returns the beams' strain energy at an energy check (J), 0 otherwise.
    double check(long step, double t, bool check_energy, const ElementState& s,
                 const std::vector<Vec3>& load, const CohesiveBeams* beams,
                 double other_power = 0.0);

    std::string state_group() const override { return "energy"; }
    void save(core::StateWriter& out) const override;
    void restore(const core::StateReader& in) override;

  private:
    double total_load_, length_, dt_;
    CriticalStep crit_;
    double work_ = 0.0, last_energy_ = kInf, stored0_ = 0.0, ke_ratio_max_ = 0.0;
    double grain_ratio_max_ = 0.0, internal_ratio_max_ = 0.0, third_ke_max_ = 0.0;
    double grain_window_ = 0.0, internal_window_ = 0.0, depth_max_ = 0.0;
    std::string unbooked_;
};

} // namespace abrade::mechanics
