#pragma once
// Virtual tensile test (MODEL.md section 2, calibration): a box or cylinder sample
// resting on z = 0 is stretched along z by frictionless platens (the bottom layer
// held in z, the top layer moved by strain * height and held), starting from the
// affine field, and relaxed with local damping to static equilibrium. Macro E is
// the platen stress over the axial strain of the middle half of the sample; macro nu
// the lateral contraction of the middle half over that strain.
#include "core/body.hpp"
#include "mechanics/cohesive_beams.hpp"

#include <functional>

namespace abrade::mechanics {

struct TensileResult {
    double youngs_modulus = 0.0;        ///< Pa: platen stress over the middle half's axial strain
    double poisson = 0.0;               ///< lateral over axial strain, both of the middle half
    double stress = 0.0;                ///< Pa
    double axial_strain = 0.0;          ///< of the middle half
    double platen_youngs_modulus = 0.0; ///< Pa: stress over the platens' strain (ends count)
    int steps = 0;
    double residual = 0.0; ///< largest out-of-balance force / mean beam force at the end
};

TensileResult virtual_tensile_test(const core::Body& sample, const BeamSection& section,
                                   double strain = 1e-4, int max_steps = 20000,
                                   double tolerance = 1e-4);

} // namespace abrade::mechanics

namespace abrade::mechanics {

struct Calibration {
    BeamSection section;   ///< calibrated r_mu and E_mu (nu_mu as given)
    TensileResult check;   ///< the tensile test at the calibrated values
    int tensile_tests = 0; ///< how many tests it took
};

/// A tensile test at given micro values: virtual_tensile_test on a body, or a
/// tensile case run by `abrade calibrate`.
using TensileTest = std::function<TensileResult(const BeamSection&)>;
using TestListener = std::function<void(int, const BeamSection&, const TensileResult&)>;

/// Finds r_mu for the macro Poisson ratio (secant), then E_mu for the macro Young's
/// modulus (the static response is linear in E_mu), each within rel_tol.
/// on_test, when given, hears after every tensile test what it found (for progress).
Calibration calibrate(const TensileTest& test, double target_youngs_modulus, double target_poisson,
                      BeamSection start, double rel_tol = 0.005, const TestListener& on_test = {});
/// The same with virtual_tensile_test on the sample.
Calibration calibrate(const core::Body& sample, double target_youngs_modulus, double target_poisson,
                      BeamSection start, double rel_tol = 0.005, const TestListener& on_test = {});

} // namespace abrade::mechanics
