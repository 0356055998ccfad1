#include "thermal/property_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace abrade::thermal {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

PropertyTable::PropertyTable(std::vector<double> temperatures, std::vector<double> values)
    : t_(std::move(temperatures)), v_(std::move(values)) {
    if (t_.empty()) throw std::invalid_argument("a property table needs at least one point");
    if (t_.size() != v_.size())
        throw std::invalid_argument("a property table needs as many values as temperatures");
    for (std::size_t k = 0; k < t_.size(); ++k) {
        if (!std::isfinite(t_[k]) || std::isnan(v_[k]) || v_[k] == -kInfinity)
            throw std::invalid_argument("a property table holds finite temperatures and finite "
                                        "or +inf values");
        if (k > 0 && !(t_[k] > t_[k - 1]))
            throw std::invalid_argument("the temperatures of a property table must increase");
    }
    cumulative_.assign(t_.size(), 0.0);
    for (std::size_t k = 1; k < t_.size(); ++k)
        cumulative_[k] = cumulative_[k - 1] + 0.5 * (v_[k - 1] + v_[k]) * (t_[k] - t_[k - 1]);
}

double PropertyTable::integral(double a, double b) const {
    return antiderivative(b) - antiderivative(a);
}

double PropertyTable::antiderivative(double temperature) const {
    if (temperature <= t_.front()) return v_.front() * (temperature - t_.front());
    if (temperature >= t_.back()) return cumulative_.back() + v_.back() * (temperature - t_.back());
    const std::size_t k = segment(temperature);
    const double d = temperature - t_[k];
    return cumulative_[k] + d * (v_[k] + 0.5 * d * (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]));
}

double PropertyTable::inverse_antiderivative(double value) const {
    if (value <= 0.0) return t_.front() + value / v_.front();
    const std::size_t n = t_.size();
    if (value >= cumulative_.back()) return t_.back() + (value - cumulative_.back()) / v_.back();
    // The segment k with cumulative_[k] <= value < cumulative_[k + 1].
    std::size_t k =
        static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), value) -
                                 cumulative_.begin()) -
        1;
    k = std::min(k, n - 2);
    // value - cumulative_[k] = v_k d + s d^2 / 2, d = T - t_k: the root that is 0 at 0,
    // in the form without cancellation.
    const double r = value - cumulative_[k];
    const double s = (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
    return t_[k] + 2.0 * r / (v_[k] + std::sqrt(v_[k] * v_[k] + 2.0 * s * r));
}

double PropertyTable::mean(double a, double b) const {
    // Below a relative span of 1e-9 the difference quotient loses its digits; the
    // property is linear there to far better than that.
    if (std::abs(b - a) <= 1e-9 * std::max(std::abs(a), std::abs(b))) return (*this)(0.5 * (a + b));
    return (antiderivative(b) - antiderivative(a)) / (b - a);
}

double PropertyTable::slope(double temperature) const {
    if (t_.size() == 1 || !covers(temperature)) return 0.0;
    const std::size_t k = segment(temperature);
    return (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
}

} // namespace abrade::thermal
