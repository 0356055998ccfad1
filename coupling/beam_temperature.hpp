#pragma once
// Temperature to beam properties (MODEL.md section 4, continuous mode): each beam
// takes the mean temperature of its two ends; E_mu follows the macro modulus table
// (E_mu(T) = E_mu(T0) E(T) / E(T0), effect temperature_stiffness) and the strength
// C sigma_f(T) its table (effect temperature_strength; inf: unbreakable).
#include "core/case_file.hpp"
#include "mechanics/cohesive_beams.hpp"
#include "thermal/property_table.hpp"

#include <optional>

namespace abrade::coupling {

class BeamTemperature {
  public:
    void set_stiffness_table(const core::CaseFile& c);
    void set_strength_table(const core::CaseFile& c);
    bool active() const { return e_macro_ || sigma_.has_value(); }
    void apply(mechanics::CohesiveBeams& beams, const std::vector<double>& temperature) const;

  private:
    std::optional<thermal::PropertyTable> e_macro_, sigma_;
    double e_room_ = 0.0, t_room_ = 0.0, constant_ = 1.0;
};

} // namespace abrade::coupling
