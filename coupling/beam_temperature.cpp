#include "coupling/beam_temperature.hpp"

#include <cmath>

namespace abrade::coupling {

namespace {
std::vector<double> kelvin(const std::vector<double>& celsius) {
    std::vector<double> out;
    for (const double x : celsius)
        out.push_back(x + kZeroCelsius);
    return out;
}
} // namespace

void BeamTemperature::set_stiffness_table(const core::CaseFile& c) {
    const std::vector<double> t = kelvin(c.reals("material.temperatures"));
    e_macro_.emplace(t, c.reals("material.youngs_modulus"));
    e_room_ = c.real("micro.youngs_modulus");
    t_room_ = t.front();
}

void BeamTemperature::set_strength_table(const core::CaseFile& c,
                                         std::vector<unsigned char> breakable) {
    breakable_ = std::move(breakable);
    sigma_.emplace(kelvin(c.reals("micro.failure_stress_temperatures")),
                   c.reals("micro.failure_stress_values"));
    constant_ = c.real("micro.failure_constant");
}

void BeamTemperature::set_expansion_table(const core::CaseFile& c, std::vector<double> rest) {
    alpha_.emplace(kelvin(c.reals("material.expansion_temperatures")),
                   c.reals("material.expansion_coefficients"));
    t_ref_ = c.real("material.expansion_reference") + kZeroCelsius;
    rest_ = std::move(rest);
}

void BeamTemperature::set_ratio_table(const core::CaseFile& c) {
    ratio_.emplace(kelvin(c.reals("micro.compressive_ratio_temperatures")),
                   c.reals("micro.compressive_ratio_values"));
}

void BeamTemperature::apply(mechanics::CohesiveBeams& beams,
                            const std::vector<double>& temp) const {
    for (Index k = 0; k < beams.size(); ++k) {
        const double ti = temp[beams.first()[k]], tj = temp[beams.second()[k]];
        const double tk = 0.5 * (ti + tj);
        if (alpha_)
            beams.set_rest_length(k, rest_[k] *
                                         (1.0 + 0.5 * (thermal_strain(ti) + thermal_strain(tj))));
        if (ratio_) beams.set_compressive_ratio(k, (*ratio_)(tk));
        if (e_macro_) beams.set_youngs_modulus(k, e_room_ * (*e_macro_)(tk) / (*e_macro_)(t_room_));
        if (sigma_ && (breakable_.empty() || breakable_[static_cast<size_t>(k)])) {
            const double sf = (*sigma_)(tk);
            beams.set_strength(k, std::isfinite(sf) ? constant_ * sf : kInf);
        }
    }
}

} // namespace abrade::coupling
