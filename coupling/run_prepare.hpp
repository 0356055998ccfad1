#pragma once
// What `abrade run`, `check` and `calibrate` share before any work: the case read
// and validated, the packing it asks for, the results folder checked writable.
#include "core/case_file.hpp"
#include "core/packing.hpp"
#include "coupling/run_case.hpp"

#include <nlohmann/json.hpp>

namespace abrade::coupling {

struct Prepared {
    core::CaseFile c;
    core::PackingParams packing;
    std::filesystem::path out;
    std::vector<std::string> effects;
};

/// Reads and checks the case (InputError at the first fault); creates nothing.
Prepared prepare(const RunOptions& o);
/// calibration.test's measures exist and measure what it reads (calibrate_case.cpp).
void check_calibration_keys(const core::CaseFile& c);
/// Keys only a mechanical scene reads are refused without one; initial.strain's size.
void check_mechanics_keys(const core::CaseFile& c, const std::vector<std::string>& effects);
/// Writes j to file through a temporary, so a reader never sees half of it.
void write_json_atomically(const nlohmann::json& j, const std::filesystem::path& file);

} // namespace abrade::coupling
