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
    std::filesystem::path restart; ///< checkpoint.h5 to continue from, or empty
};

struct RunResult {
    std::filesystem::path dir;
    int stopped_by_signal = 0; ///< SIGINT or SIGTERM stopped it (checkpoint written)
};

/// Validates the case without running it; throws InputError.
void check_case(const RunOptions& options);
/// Runs the case and writes its results. A NumericalError still leaves summary.json
/// (status "numerical_failure", the message) and what was written before it.
RunResult run_case(const RunOptions& options);
/// `abrade calibrate`: the virtual tensile test on the case's body (box or cylinder),
/// r_mu and E_mu fitted to [calibration]; writes calibration.json, returns its path.
std::filesystem::path calibrate_case(const RunOptions& options);

} // namespace abrade::coupling
