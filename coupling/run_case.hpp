#pragma once
// `abrade run` and `abrade check`: from a case file to a results directory.
#include <filesystem>
#include <string>
#include <vector>

namespace abrade::coupling {

struct RunOptions {
    std::filesystem::path case_file;
    std::filesystem::path output_dir; ///< empty: runs/<case name>
    std::vector<std::string> overrides;
    bool quiet = false;
};

/// Validates the case without running it; throws InputError.
void check_case(const RunOptions& options);
/// Runs the case and writes its results; returns the results directory.
std::filesystem::path run_case(const RunOptions& options);
/// `abrade calibrate`: the virtual tensile test on the case's body (box or cylinder),
/// r_mu and E_mu fitted to [calibration]; writes calibration.json, returns its path.
std::filesystem::path calibrate_case(const RunOptions& options);

} // namespace abrade::coupling
