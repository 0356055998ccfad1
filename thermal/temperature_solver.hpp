#pragma once
// What a scene needs of a time integrator for the element temperatures: advance to
// a time, restart after the coefficients jumped, the temperatures, its statistics.
// Two implementations: CVODE (BDF, cvode_solver.hpp), the default, and forward
// Euler on the enthalpies at a fraction of its stability limit (explicit_solver.hpp;
// thermal.solver, thermal.explicit_fraction).
#include <array>
#include <vector>

namespace abrade::thermal {

struct SolverStats {
    long steps = 0, rhs_evals = 0, linear_iterations = 0, preconditioner_setups = 0,
         error_test_failures = 0, nonlinear_failures = 0, jtimes_evals = 0;
    SolverStats& operator+=(const SolverStats& o) {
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

/// The heat's books a solver integrates (ThermalNetwork::book_rates), J.
using Books = std::array<double, 3>;

class TemperatureSolver {
  public:
    virtual ~TemperatureSolver() = default;
    /// Advances to t_out; temperatures() then holds T(t_out). Throws NumericalError.
    virtual void advance(double t_out) = 0;
    /// After the network's coefficients jumped (sources switched, beams broke).
    virtual void reinit() = 0;
    virtual const std::vector<double>& temperatures() const = 0;
    virtual double time() const = 0;
    /// Steps and right-hand-side evaluations (and, for CVODE, its other counters).
    virtual SolverStats stats() const = 0;
    /// A run restarted from a checkpoint counts the work done before it.
    virtual void add_prior_stats(const SolverStats& prior) = 0;
    /// The network's book rates (ThermalNetwork::book_rates) integrated from the
    /// solver's start to time() alongside the temperatures (J): [0] the heat in
    /// through the sources and sinks, [1] the heat conducted into held elements.
    virtual Books books() const = 0;
    /// A run restarted from a checkpoint starts its books from the checkpoint's
    /// (summed in the same order as the run that wrote it).
    virtual void add_prior_books(const Books& prior) = 0;
};

} // namespace abrade::thermal
