#pragma once
// Everything the wear scene needs to take its next step as if it had never
// stopped: the integrator state (positions, velocities, orientations, angular
// velocities and the forces of the last step, which Verlet's first half-kick uses),
// the held degrees of freedom, the failure state of every beam and the properties
// the temperatures gave it, the contact list's reference positions, the third
// body, the temperatures with their heat input, and the measures and series so far.
// CVODE restarts its BDF history at every coupling boundary anyway, so a
// checkpoint taken there restarts it identically from the temperatures.
#include "core/series_table.hpp"
#include "core/types.hpp"
#include "mechanics/element_state.hpp"
#include "thermal/cvode_solver.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace abrade::coupling {

struct WearCheckpoint {
    // What it belongs to.
    std::uint64_t body_hash = 0;
    std::string effects; ///< comma separated, sorted
    double dt = 0.0;
    // Where the run is.
    long step = 0;
    double time = 0.0;
    long next_output = 1;
    // Elements.
    std::vector<Vec3> x, v, w, f, torque;
    std::vector<mechanics::Quat> q;
    std::vector<unsigned char> fixed, third, escaped;
    std::vector<int> intact;
    // Beams.
    std::vector<unsigned char> broken;
    std::vector<double> break_time, youngs_modulus, strength;
    // Contacts.
    std::vector<Vec3> x_at_rebuild;
    long rebuilds = 0;
    // Heat (empty without conduction).
    std::vector<double> temperature, power;
    thermal::CvodeStats cvode;
    double energy_in = 0.0; ///< J, heat in so far
    // Measures so far.
    double wear_volume = 0.0, onset = -1.0, work = 0.0, max_height = 0.0, last_energy = 0.0,
           peak = 0.0;
    long third_count = 0, broken_count = 0, escaped_count = 0;
    double escaped_energy = 0.0, stored0 = 0.0;
    long conducting_contacts_max = 0;
    core::SeriesTable series;
    std::vector<double> vtk_times;
};

/// Writes atomically: a temporary file in the same folder, then rename.
void save_checkpoint(const WearCheckpoint& c, const std::filesystem::path& file);
/// Throws InputError when the file is missing or is not an abrade checkpoint.
WearCheckpoint load_checkpoint(const std::filesystem::path& file);

/// A hash of the body's elements and beams (radii, positions, ends), so a checkpoint
/// is only applied to the body it was written for.
std::uint64_t body_hash(const std::vector<double>& radius, const std::vector<Vec3>& position,
                        const std::vector<Index>& first, const std::vector<Index>& second);

} // namespace abrade::coupling
