#pragma once
// `abrade fit`: finds the value of one case key that makes a measure of
// summary.json reach a target, by bisection in log space (the measure must be
// monotonic in the key over [low, high]). Used to fit sigma_f to a wear volume, as
// the paper did on the WFA tribometer.
#include "coupling/run_case.hpp"

#include <string>

namespace abrade::coupling {

struct FitOptions {
    RunOptions run;      ///< the case; output_dir holds one folder per evaluation
    std::string key;     ///< e.g. micro.failure_stress
    std::string measure; ///< e.g. wear_volume_mm3
    double target = 0.0;
    double low = 0.0, high = 0.0;
    double rel_tol = 0.02;
    int max_runs = 12;
};

struct FitResult {
    double value = 0.0;
    double measure = 0.0;
    int runs = 0;
};

FitResult fit_key(const FitOptions& options);

} // namespace abrade::coupling
