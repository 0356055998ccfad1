#include "mechanics/load_shares.hpp"

#include <cmath>
#include <stdexcept>

namespace abrade::mechanics {

std::vector<double> boussinesq_shares(const std::vector<Vec3>& centre,
                                      const std::vector<double>& radius, const Vec3& point) {
    std::vector<double> w(centre.size());
    double sum = 0.0;
    for (size_t k = 0; k < centre.size(); ++k) {
        const Vec3 d = centre[k] - point;
        const double z = d[2], rho = d.norm();
        if (!(z > 0))
            throw std::invalid_argument(
                "boussinesq_shares: an element at or below the point force");
        const double q = z / rho; // z^3 / rho^5 = q^3 / rho^2
        w[k] = radius[k] * radius[k] * q * q * q / (rho * rho);
        sum += w[k];
    }
    for (double& x : w)
        x /= sum;
    return w;
}

} // namespace abrade::mechanics
