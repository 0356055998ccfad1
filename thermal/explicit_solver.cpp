#include "thermal/explicit_solver.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace abrade::thermal {

ExplicitSolver::ExplicitSolver(const ThermalNetwork& network, std::vector<double> initial,
                               double t0, double safety)
    : net_(network), t_(std::move(initial)), power_(t_.size()), time_(t0), safety_(safety) {}

void ExplicitSolver::advance(double t_out) {
    if (t_out <= time_) return;
    const double dt = safety_ * net_.explicit_limit(t_.data());
    const double span = t_out - time_;
    const auto n = std::max<long>(1, static_cast<long>(std::ceil(span / std::min(dt, span))));
    const double h = span / static_cast<double>(n); // equal steps that land on t_out
    const PropertyTable& c_p = net_.material().heat_capacity;
    const double density = net_.material().density;
    const std::vector<double>& volume = net_.volume();
    for (long k = 0; k < n; ++k) {
        net_.power(t_.data(), power_.data());
        double books[ThermalNetwork::kBooks];
        net_.book_rates(t_.data(), books); // forward Euler too
        for (int b = 0; b < ThermalNetwork::kBooks; ++b)
            books_[static_cast<size_t>(b)] += h * books[b];
        // Each element's enthalpy takes the step's heat, and its temperature follows
        // from c_p's antiderivative: the heat the books count is the heat stored,
        // whatever c_p does over the step (a step in T would store C(T) dT, off by
        // c_p' dT^2 / 2 per step).
        for (size_t i = 0; i < t_.size(); ++i)
            if (power_[i] != 0.0)
                t_[i] = c_p.inverse_antiderivative(c_p.antiderivative(t_[i]) +
                                                   h * power_[i] / (density * volume[i]));
    }
    stats_.steps += n;
    stats_.rhs_evals += n;
    for (size_t i = 0; i < t_.size(); ++i)
        if (!std::isfinite(t_[i])) {
            std::ostringstream os;
            os << "explicit thermal step: temperature of element " << i << " is " << t_[i]
               << " at t = " << t_out << " s";
            throw NumericalError(os.str());
        }
    time_ = t_out;
}

long explicit_euler(const ThermalNetwork& network, std::vector<double>& temperature, double t0,
                    double t1, double dt) {
    std::vector<double> rate(temperature.size());
    long steps = 0;
    for (double t = t0; t < t1 - 1e-15 * t1; t += dt, ++steps) {
        const double h = std::min(dt, t1 - t);
        network.rhs(temperature.data(), rate.data());
        for (size_t i = 0; i < temperature.size(); ++i)
            temperature[i] += h * rate[i];
    }
    return steps;
}

} // namespace abrade::thermal
