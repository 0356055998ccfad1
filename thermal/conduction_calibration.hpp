#pragma once
// Virtual conduction test (MODEL.md section 5): a bar of packed material (a box,
// long along z) between two fixed temperatures, its bottom and top faces. At
// steady state the bar's conductivity is the heat flow across its middle section
// over the area and the temperature gradient fitted in its middle half. Since the
// network is linear in A_th, the thermal radius ratio that gives a target K
// follows from one test: r_th = r_trial sqrt(K_target / K_measured).
#include "thermal/thermal_network.hpp"

namespace abrade::thermal {

/// The steady state of the network with its elements `held` at their temperatures in
/// `start`, by Newton's method on dT/dt = 0 (sparse LU) over the free elements a
/// conducting path joins to a held one; the others (floaters, islands) keep their start,
/// as no heat reaches them. The frozen-coefficient Jacobian is exact where dT/dt is zero
/// (the Kirchhoff form's flows are linear in Phi, and the capacity's slope multiplies a
/// zero flow), so a constant conductivity takes one solve and a table a few; converged
/// when no element moves by more than 1e-12 of `span` (K). Throws NumericalError if
/// the matrix is singular or 50 iterations do not converge.
std::vector<double> steady_state(const ThermalNetwork& network, std::vector<double> start,
                                 const std::vector<Index>& held, double span);

struct ConductionResult {
    double conductivity = 0.0;      ///< W/mK, measured
    double profile_deviation = 0.0; ///< slice-mean T against the linear fit, / span
    double heat_flow = 0.0;         ///< W through the middle section
};

ConductionResult virtual_conduction_test(const core::Body& bar, const Material& material,
                                         double thermal_radius_ratio);

struct ThermalCalibration {
    double ratio = 0.0;
    double mean_conductivity = 0.0;       ///< over the bars, at the calibrated ratio
    std::vector<ConductionResult> checks; ///< each bar at the calibrated ratio
};

/// Calibrates on the mean conductivity of several bars (packings differ by a few %).
ThermalCalibration calibrate_thermal_radius(const std::vector<core::Body>& bars,
                                            const Material& material, double target_conductivity);

} // namespace abrade::thermal
