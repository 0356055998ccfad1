#pragma once
// A material property as a function of temperature: linear between the table's
// points. Outside the table the end value is held (clamped), so a run that heats
// past the table keeps the last known property; callers can ask whether a
// temperature was outside (for the stability reports).
#include <string>
#include <vector>

namespace abrade::thermal {

class PropertyTable {
  public:
    /// temperatures in K, strictly increasing; values of the same length (>= 1).
    /// Throws std::invalid_argument naming the problem.
    PropertyTable(std::vector<double> temperatures, std::vector<double> values);
    double operator()(double temperature) const;
    /// d(value)/dT at the temperature (0 outside the table).
    double slope(double temperature) const;
    /// Integral from the first table temperature to T, from cumulative sums at the
    /// table's points (exact for the piecewise-linear table, held values outside;
    /// O(log n), no allocation; the Kirchhoff transform of the conduction network).
    double antiderivative(double temperature) const;
    /// Integral of the property from a to b: antiderivative(b) - antiderivative(a).
    double integral(double a, double b) const;
    /// Mean of the property over [a, b] (its value at a when a == b).
    double mean(double a, double b) const;
    bool covers(double temperature) const {
        return temperature >= t_.front() && temperature <= t_.back();
    }
    const std::vector<double>& temperatures() const { return t_; }
    const std::vector<double>& values() const { return v_; }

  private:
    std::size_t segment(double temperature) const;
    std::vector<double> t_, v_;
    std::vector<double> cumulative_; ///< integral from t_.front() to each t_[k]
};

} // namespace abrade::thermal
