#pragma once
// A scene: the parts the case's effects call for, and nothing else. The builder
// makes the common parts (the mechanical stage when any effect is mechanical, the
// workpiece), then lets every listed effect add itself in registry order
// (effect_registry.hpp), then finishes the stages. One loop (scene_loop.cpp) runs
// every scene, thermal-only, mechanics-only and coupled alike.
#include "core/body.hpp"
#include "core/case_file.hpp"
#include "coupling/beam_temperature.hpp"
#include "coupling/heat_stage.hpp"
#include "coupling/mechanics_stage.hpp"
#include "coupling/scene_output.hpp"
#include "coupling/set_measures.hpp"
#include "coupling/wear_measures.hpp"
#include "mechanics/workpiece.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace abrade::coupling {

struct Scene {
    Scene(const core::CaseFile& c, core::Body& body, std::vector<std::string> effects);
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    const core::CaseFile& c;
    core::Body& body;
    const std::vector<std::string> effects;       ///< sorted
    std::vector<mechanics::Workpiece> workpieces; ///< planes; heat uses the first

    std::optional<MechanicsStage> mech; ///< any mechanical effect
    std::optional<WearMeasures> wear;   ///< with the mechanics
    std::optional<HeatStage> heat;      ///< conduction
    BeamTemperature beam_temperature;
    std::optional<SetMeasures> measures;        ///< [measure.NAME], when the case has any
    std::vector<Vec3> start_positions;          ///< for the measured displacements
    bool failure = false;                       ///< beams break
    double melting = 0.0;                       ///< K: effect melting, else 0
    bool sweep = false;                         ///< effect debris_removal
    std::vector<unsigned char> breakable_beams; ///< two_zone: only these may break
    long interval = 1;                          ///< mechanical steps per thermal interval
    /// run.stop_column: its index in the series (-1: none), the fraction of its peak
    /// magnitude under which the run stops, and the broken_beams column, whose first
    /// nonzero row starts the watch (a dynamic start's first rows swing).
    long stop_column = -1, broken_column = -1;
    double stop_below_peak = 0.0;

    /// Time step and count of the loop: the mechanical ones, or, without mechanics,
    /// the output interval.
    double dt = 0.0;
    long n_steps = 0;
    double time_of(long step) const;
    bool coupling_boundary(long k) const {
        return !heat || !mech || k % interval == 0 || k == n_steps;
    }
    /// The effects, comma separated: what a checkpoint must match.
    std::string joined_effects() const;
    /// Every owner of state, in restore order.
    std::vector<core::StateOwner*> owners();
    const std::vector<unsigned char>* broken() const {
        return mech && mech->beams ? &mech->beams->broken() : nullptr;
    }

    // Where the run is.
    long step = 0, next_output = 1;
    std::string restarted_from, checkpoint;
    long restart_step = 0;
    double setup_s = 0.0, loop_s = 0.0;
    /// What the setup found questionable but legal (said on stderr, kept in
    /// summary.json's warnings).
    std::vector<std::string> warnings;
    SceneOutput output;
};

/// Builds the scene the effects call for (the body is moved onto the workpiece
/// when the scene has mechanics).
std::unique_ptr<Scene> build_scene(const core::CaseFile& c, core::Body& body,
                                   const std::vector<std::string>& effects);

/// Where a run writes, and where it starts.
struct SceneIo {
    std::filesystem::path out; ///< results directory (exists)
    bool vtk = true, results_h5 = true, quiet = false;
    std::filesystem::path restart; ///< a checkpoint to continue from, or empty
};

/// Runs the scene to run.t_end (or to SIGINT/SIGTERM, see core/stop_signal.hpp);
/// writes series.csv, results.h5, VTK steps and, with mechanics, checkpoint.h5;
/// returns the measures for summary.json ("stopped_by_signal" when a signal stopped
/// it). Throws NumericalError on instability or non-finite state, InputError for a
/// checkpoint that does not fit the case.
nlohmann::json run_scene(Scene& scene, const SceneIo& io);

} // namespace abrade::coupling
