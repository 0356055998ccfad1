#pragma once
// The energy watch of an explicit mechanical run: every step, each number of the
// state is finite (caught in the step it appears, naming the field and the
// element); every 10 steps, the mechanical energy against the work of the loads.
// An explicit instability grows without bound, far past what the loads have done,
// and geometrically: either stops the run with NumericalError and a diagnosis.
#include "core/state_io.hpp"
#include "mechanics/cohesive_beams.hpp"
#include "mechanics/time_step.hpp"

namespace abrade::mechanics {

class EnergyWatch final : public core::StateOwner {
  public:
    /// total_load: N, the loads' magnitude; length: m, a length scale of the body
    /// (the mean element radius) for the floor of the runaway test.
    EnergyWatch(double total_load, double length, double dt, CriticalStep critical)
        : total_load_(total_load), length_(length), dt_(dt), crit_(critical) {}
    /// Elastic energy the contacts hold at the start (a packing's overlaps).
    void set_stored_at_start(double e) { stored0_ = e; }
    double stored_at_start() const { return stored0_; }
    /// The largest kinetic over beam strain energy at the energy checks (0 before any
    /// strain): how far from quasi-static the run went.
    double kinetic_to_elastic_max() const { return ke_ratio_max_; }
    /// After the step's second kick; `check_energy` on every tenth step and the last.
    /// other_power: W put in by other means than the loads (prescribed motion).
    void check(long step, double t, bool check_energy, const ElementState& s,
               const std::vector<Vec3>& load, const CohesiveBeams* beams, double other_power = 0.0);

    std::string state_group() const override { return "energy"; }
    void save(core::StateWriter& out) const override;
    void restore(const core::StateReader& in) override;

  private:
    double total_load_, length_, dt_;
    CriticalStep crit_;
    double work_ = 0.0, last_energy_ = kInf, stored0_ = 0.0, ke_ratio_max_ = 0.0;
};

} // namespace abrade::mechanics
