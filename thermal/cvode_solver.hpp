#pragma once
// SUNDIALS CVODE (BDF, variable order and step) for the conduction network, with
// SPGMR and a Jacobi preconditioner (the diagonal of I - gamma J). Every SUNDIALS
// object is owned by an RAII handle. A CVODE failure throws NumericalError saying
// when and why.
#include "thermal/thermal_network.hpp"

#include <memory>
#include <string>
#include <vector>

namespace abrade::thermal {

struct CvodeSettings {
    double rtol = 1e-5;
    double atol = 1e-3; ///< K
    long max_steps = 500000;
};

struct CvodeStats {
    long steps = 0, rhs_evals = 0, linear_iterations = 0, preconditioner_setups = 0,
         error_test_failures = 0, nonlinear_failures = 0, jtimes_evals = 0;
    CvodeStats& operator+=(const CvodeStats& o) {
        steps += o.steps;
        rhs_evals += o.rhs_evals;
        linear_iterations += o.linear_iterations;
        preconditioner_setups += o.preconditioner_setups;
        error_test_failures += o.error_test_failures;
        nonlinear_failures += o.nonlinear_failures;
        jtimes_evals += o.jtimes_evals;
        return *this;
    }
};

class CvodeSolver {
  public:
    CvodeSolver(const ThermalNetwork& network, std::vector<double> initial, double t0,
                const CvodeSettings& settings);
    ~CvodeSolver();
    CvodeSolver(const CvodeSolver&) = delete;
    CvodeSolver& operator=(const CvodeSolver&) = delete;

    /// Advances to t_out; temperatures() then holds T(t_out).
    void advance(double t_out);
    /// After the network's coefficients jumped (sources switched, beams broke):
    /// restart the BDF history from the current state.
    void reinit();
    const std::vector<double>& temperatures() const { return t_; }
    double time() const { return time_; }
    /// Statistics summed over every restart.
    CvodeStats stats() const;
    /// A run restarted from a checkpoint counts the work done before it.
    void add_prior_stats(const CvodeStats& prior);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    CvodeStats before_reinit_; ///< CVodeReInit zeroes CVODE's counters; keep the sum
    /// After a reinit and before the next CVode call, the linear solver's counters
    /// still hold the last interval (CVODE zeroes them on that call): counted already.
    bool counted_ = false;
    std::vector<double> t_;
    double time_;
};

/// Forward Euler at a fixed step (for the comparison benchmark); returns steps taken.
long explicit_euler(const ThermalNetwork& network, std::vector<double>& temperature, double t0,
                    double t1, double dt);

} // namespace abrade::thermal
