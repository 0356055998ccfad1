#pragma once
// checkpoint.h5: everything a scene needs to take its next step as if it had never
// stopped. The file keeps a header (what it belongs to: the body's hash, the
// effects, the time step; where the run is) and one group per owner of state,
// which each owner writes and reads itself (core/state_io.hpp). Written at coupling
// boundaries only.
#include <cstdint>
#include <filesystem>
#include <string>

namespace abrade::coupling {

struct Scene;

struct CheckpointHeader {
    std::uint64_t body_hash = 0;
    std::string effects; ///< comma separated, sorted
    double dt = 0.0;
    long step = 0;
    double time = 0.0;
    long next_output = 1;
};

/// Throws InputError when the file is missing or is not an abrade checkpoint.
CheckpointHeader read_checkpoint_header(const std::filesystem::path& file);
/// Writes atomically: a temporary file in the same folder, then rename.
void save_checkpoint(Scene& scene, const std::filesystem::path& file);
/// Puts the checkpoint's state into the scene; InputError when it does not fit.
void restore_checkpoint(Scene& scene, const std::filesystem::path& file);

} // namespace abrade::coupling
