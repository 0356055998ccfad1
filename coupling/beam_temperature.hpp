#pragma once
// Temperature to beam properties (MODEL.md section 4, continuous mode): each beam
// takes the mean temperature of its two ends; E_mu follows the macro modulus table
// (E_mu(T) = E_mu(T0) E(T) / E(T0), effect temperature_stiffness) and the strength
// C sigma_f(T) its table (effect temperature_strength; inf: unbreakable). Effect
// thermal_expansion sets each beam's free length: L0(T) = L0_packed (1 + (eps(T_i) +
// eps(T_j)) / 2), eps(T) = alpha_s(T) (T - T_ref) with alpha_s the secant coefficient
// from T_ref: the mean of the ends' thermal strains, the trapezoid rule of the
// strain along a beam whose temperature runs linearly between its ends. Effect
// ductile_transition sets each beam's Coulomb-Mohr ratio m(T) at its mean temperature:
// brittle (m large: compression far stronger than tension) where cold, ductile (m
// near 1: alike, as von Mises) where hot.
#include "core/case_file.hpp"
#include "mechanics/cohesive_beams.hpp"
#include "thermal/property_table.hpp"

#include <optional>

namespace abrade::coupling {

class BeamTemperature {
  public:
    void set_stiffness_table(const core::CaseFile& c);
    /// `breakable`: empty, every beam; else only those flagged take the table (the
    /// others stay unbreakable).
    void set_strength_table(const core::CaseFile& c, std::vector<unsigned char> breakable);
    /// rest: the beams' packed rest lengths, the lengths at material.expansion_reference.
    void set_expansion_table(const core::CaseFile& c, std::vector<double> rest);
    /// Effect ductile_transition: the element-stress criterion's m follows the beam's
    /// temperature through micro.compressive_ratio_temperatures / _values.
    void set_ratio_table(const core::CaseFile& c);
    bool active() const { return e_macro_ || sigma_ || alpha_ || ratio_; }
    bool expands() const { return alpha_.has_value(); }
    /// The free thermal strain at temperature t (K) of effect thermal_expansion.
    double thermal_strain(double t) const { return (*alpha_)(t) * (t - t_ref_); }
    void apply(mechanics::CohesiveBeams& beams, const std::vector<double>& temperature) const;

  private:
    std::optional<thermal::PropertyTable> e_macro_, sigma_, alpha_, ratio_;
    double e_room_ = 0.0, t_room_ = 0.0, constant_ = 1.0, t_ref_ = 0.0;
    std::vector<unsigned char> breakable_;
    std::vector<double> rest_; ///< m, packed rest length per beam
};

} // namespace abrade::coupling
