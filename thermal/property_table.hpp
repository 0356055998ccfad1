#pragma once
// A material property as a function of temperature: linear between the table's
// points. Outside the table the end value is held (clamped), so a run that heats
// past the table keeps the last known property; callers can ask whether a
// temperature was outside (for the stability reports).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace abrade::thermal {

class PropertyTable {
  public:
    /// temperatures in K, strictly increasing; values of the same length (>= 1).
    /// Throws std::invalid_argument naming the problem.
    PropertyTable(std::vector<double> temperatures, std::vector<double> values);
    /// Inline: the heat solve's right-hand side takes two per element and beam.
    double operator()(double temperature) const;
    /// d(value)/dT at the temperature (0 outside the table).
    double slope(double temperature) const;
    /// Integral from the first table temperature to T, from cumulative sums at the
    /// table's points (exact for the piecewise-linear table, held values outside;
    /// O(log n), no allocation; the Kirchhoff transform of the conduction network).
    double antiderivative(double temperature) const;
    /// The temperature whose antiderivative is `value`: the inverse of antiderivative
    /// for a table of positive finite values (a heat capacity), which makes it strictly
    /// increasing; within a segment the root of its quadratic.
    double inverse_antiderivative(double value) const;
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

inline std::size_t PropertyTable::segment(double temperature) const {
    // The first point above the temperature (std::upper_bound's), by a scan on the
    // short tables of materials, a bisection on long ones: the same segment.
    std::size_t k = 0;
    const std::size_t n = t_.size();
    if (n <= 16) {
        while (k < n && !(temperature < t_[k]))
            ++k;
    } else {
        k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), temperature) -
                                     t_.begin());
    }
    return std::clamp<std::size_t>(k, 1, n - 1) - 1;
}

inline double PropertyTable::operator()(double temperature) const {
    if (t_.size() == 1 || temperature <= t_.front()) return v_.front();
    if (temperature >= t_.back()) return v_.back();
    const std::size_t k = segment(temperature);
    if (temperature == t_[k]) return v_[k];
    // A segment with an infinite end is infinite inside (a strength table can make a
    // range unbreakable and step to a finite value at a point).
    if (std::isinf(v_[k]) || std::isinf(v_[k + 1])) return std::numeric_limits<double>::infinity();
    const double w = (temperature - t_[k]) / (t_[k + 1] - t_[k]);
    return v_[k] + w * (v_[k + 1] - v_[k]);
}

} // namespace abrade::thermal
