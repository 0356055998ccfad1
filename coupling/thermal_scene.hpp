#pragma once
// The thermal part of a scene: the conduction network with the heat inputs and
// losses the case asks for, and the thermal measures (peak temperature, height of
// the 200 C isotherm).
#include "core/body.hpp"
#include "core/case_file.hpp"
#include "thermal/cvode_solver.hpp"
#include "thermal/explicit_solver.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace abrade::coupling {

struct ThermalScene {
    std::unique_ptr<thermal::ThermalNetwork> network;
    std::vector<Index> heated; ///< elements receiving the imposed flux
    double heated_area = 0.0;  ///< m2
    double initial = 293.15;   ///< K
    thermal::CvodeSettings cvode;
    bool explicit_solver = false; ///< thermal.solver = "explicit"
    /// The scene's time integrator, starting from the given temperatures at t0.
    std::unique_ptr<thermal::TemperatureSolver> make_solver(std::vector<double> start,
                                                            double t0) const;
    /// "cvode" or "explicit": the key of its statistics in summary.json.
    const char* solver_name() const { return explicit_solver ? "explicit" : "cvode"; }
};

/// Checks the [thermal] and [material] keys against the body and builds the scene
/// (the sets it names were checked by check_thermal_sets, before anything was written).
ThermalScene build_thermal_scene(const core::CaseFile& c, const core::Body& body,
                                 const std::vector<std::string>& effects);
/// Validation of the keys that needs no body (runs before packing).
void check_thermal_keys(const core::CaseFile& c, const core::Shape& shape,
                        const std::vector<std::string>& effects);

/// The sets the [thermal] keys name exist in the body and are not empty (after the
/// sets are made, before anything is written).
void check_thermal_sets(const core::CaseFile& c, const core::Body& body);

/// CVODE's statistics as they go into summary.json.
nlohmann::json to_json(const thermal::CvodeStats& st);

/// Highest point of the isotherm T = level, interpolated along the intact beams whose
/// ends straddle it (0 when no element reaches it); reference positions.
double isotherm_height(const core::Body& body, const std::vector<double>& temperature, double level,
                       const std::vector<unsigned char>* broken = nullptr);

} // namespace abrade::coupling
