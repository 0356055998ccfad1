#pragma once
// Save a packed body to HDF5 and load it back, so a case need not pack anew every
// run. The file carries the fingerprint of the packing parameters; a file made
// for other parameters is not used.
#include "core/body.hpp"

#include <filesystem>
#include <optional>

namespace abrade::viz {

void save_body(const core::Body& body, const std::filesystem::path& file);
/// The body in the file, if the file exists and holds a body with this fingerprint.
std::optional<core::Body> load_body(const std::filesystem::path& file, std::uint64_t fingerprint);

} // namespace abrade::viz
