#pragma once
// SUNDIALS CVODE (BDF, variable order and step) for the conduction network. Two
// linear solvers for the Newton systems (I - gamma J) x = b (thermal.linear_solver):
// SPGMR with a Jacobi preconditioner (the diagonal of I - gamma J; matrix-free), or
// KLU, a sparse direct solver on the assembled Jacobian (the network's pattern; a
// new symbolic analysis when contacts change it). Every SUNDIALS object is owned by
// an RAII handle. A CVODE failure throws NumericalError saying when and why.
#include "thermal/temperature_solver.hpp"
#include "thermal/thermal_network.hpp"

#include <memory>
#include <string>
#include <vector>

namespace abrade::thermal {

static_assert(std::tuple_size_v<Books> == ThermalNetwork::kBooks);

enum class LinearSolver { Spgmr, Klu };

struct CvodeSettings {
    double rtol = 1e-5;
    double atol = 1e-3; ///< K
    long max_steps = 500000;
    LinearSolver linear_solver = LinearSolver::Spgmr;
};

class CvodeSolver final : public TemperatureSolver {
  public:
    CvodeSolver(const ThermalNetwork& network, std::vector<double> initial, double t0,
                const CvodeSettings& settings);
    ~CvodeSolver() override;
    CvodeSolver(const CvodeSolver&) = delete;
    CvodeSolver& operator=(const CvodeSolver&) = delete;

    /// Advances to t_out; temperatures() then holds T(t_out).
    void advance(double t_out) override;
    /// After the network's coefficients jumped (sources switched, beams broke):
    /// restart the BDF history from the current state.
    void reinit() override;
    const std::vector<double>& temperatures() const override { return t_; }
    double time() const override { return time_; }
    /// Statistics summed over every restart.
    SolverStats stats() const override;
    /// A run restarted from a checkpoint counts the work done before it.
    void add_prior_stats(const SolverStats& prior) override;
    /// CVODE's quadratures of the book rates: integrated with the temperatures'
    /// steps, outside their error test, so the temperatures are the same bits with
    /// or without them.
    Books books() const override;
    void add_prior_books(const Books& prior) override { books_before_ = prior; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    SolverStats before_reinit_; ///< CVodeReInit zeroes CVODE's counters; keep the sum
    /// After a reinit and before the next CVode call, the linear solver's counters
    /// still hold the last interval (CVODE zeroes them on that call): counted already.
    bool counted_ = false;
    Books books_before_{}, books_now_{}; ///< before the last reinit; since
    std::vector<double> t_;
    double time_;
};

} // namespace abrade::thermal
