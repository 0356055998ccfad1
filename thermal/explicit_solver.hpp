#pragma once
// Forward Euler for the conduction network at a fraction of its stability limit,
// the limit taken anew at the start of every advance (capacities and conductivities
// follow the temperatures), stepping each element's enthalpy by its power and
// taking the temperature from c_p's antiderivative, so the heat's books close to
// round-off. Explicit stepping needs no linear algebra but takes steps of the order
// of the smallest element's diffusion time, so tiny elements make it expensive
// (thermal.solver = "explicit"; what it costs against CVODE: docs/study.md).
#include "thermal/temperature_solver.hpp"
#include "thermal/thermal_network.hpp"

namespace abrade::thermal {

class ExplicitSolver final : public TemperatureSolver {
  public:
    ExplicitSolver(const ThermalNetwork& network, std::vector<double> initial, double t0,
                   double safety = 0.9);
    void advance(double t_out) override;
    void reinit() override {}
    const std::vector<double>& temperatures() const override { return t_; }
    double time() const override { return time_; }
    SolverStats stats() const override { return stats_; }
    void add_prior_stats(const SolverStats& prior) override { stats_ += prior; }
    Books books() const override { return books_; }
    void add_prior_books(const Books& prior) override { books_ = prior; }

  private:
    const ThermalNetwork& net_;
    std::vector<double> t_, power_; ///< K; W per element (the step's)
    double time_, safety_;
    SolverStats stats_;
    Books books_{};
};

/// Forward Euler at a fixed step (for the comparison benchmark); returns steps taken.
long explicit_euler(const ThermalNetwork& network, std::vector<double>& temperature, double t0,
                    double t1, double dt);

} // namespace abrade::thermal
