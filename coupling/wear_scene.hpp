#pragma once
// The mechanical wear scene (MODEL.md sections 2-4): cohesive beams with failure,
// the workpiece plane with Tangential Friction, contacts and adhesion between
// elements not bonded, the load on the pressure surface, the third body and the
// wear measures. Two-zone mode gives the bottom zone the hot micro properties and
// makes top-zone beams unbreakable.
#include "core/body.hpp"
#include "core/case_file.hpp"
#include "core/field_registry.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace abrade::coupling {

bool is_mechanical(const std::string& effect);
/// Checks the keys and the effects' needs that require no body (before packing).
void check_wear_keys(const core::CaseFile& c, const core::Shape& shape,
                     const std::vector<std::string>& effects);

/// Where the scene writes, and where it starts.
struct WearSceneIo {
    std::filesystem::path out; ///< results directory (exists)
    bool vtk = true, results_h5 = true, quiet = false;
    std::filesystem::path restart; ///< a checkpoint to continue from, or empty
    std::vector<double> vtk_times; ///< set from the checkpoint on a restart
};

/// Runs the scene to run.t_end (or to SIGINT/SIGTERM, see core/stop_signal.hpp);
/// writes series.csv, results.h5, VTK steps and checkpoint.h5; returns the measures
/// for summary.json ("stopped_by_signal" when a signal stopped it). Throws
/// NumericalError on instability or non-finite state, InputError for a checkpoint
/// that does not fit the case.
nlohmann::json run_wear_scene(const core::CaseFile& c, core::Body& body,
                              const std::vector<std::string>& effects, const WearSceneIo& io);

/// Height of the cap of a sphere of radius r whose volume is v (Newton).
double cap_height_for_volume(double r, double v);

} // namespace abrade::coupling
