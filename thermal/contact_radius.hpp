#pragma once
// The radius a of a conducting contact between two elements (effect
// contact_conduction, G = 2 K a). A DEM contact's overlap follows its spring
// stiffness kappa, not the material's: sqrt(R_eff delta) is the area a soft spring
// gives, too large or too small for heat. The real-contact choice (as Kratos
// ThermalDEM's "real contact" models do) takes Hertz's radius for the force the
// spring carries: a = (3 F R_eff / 4 E*)^(1/3), F = kappa delta.
#include <cmath>
#include <cstddef>
#include <vector>

namespace abrade::thermal {

struct ContactRadius {
    double hertz_factor = 0.0; ///< 3 kappa / 4 E*; 0: the overlap's radius

    /// Hertz's radius for two alike elements of Young's modulus E and Poisson's ratio
    /// nu (E* = E / 2 (1 - nu^2)) on springs of stiffness kappa (N/m).
    static ContactRadius hertz(double kappa, double youngs, double poisson) {
        return {3.0 * kappa / (4.0 * youngs / (2.0 * (1.0 - poisson * poisson)))};
    }
    /// m, for the pair's R_eff and overlap delta (m).
    double operator()(double r_eff, double overlap) const {
        return hertz_factor > 0 ? std::cbrt(hertz_factor * r_eff * overlap)
                                : std::sqrt(r_eff * overlap);
    }
};

/// Hertz's contact radius of a sphere of radius r (m) pressed by force f (N) on a
/// flat, with the pair's contact modulus E* (Pa): (3 f r / 4 E*)^(1/3).
inline double hertz_radius(double force, double radius, double e_star) {
    return std::cbrt(3.0 * force * radius / (4.0 * e_star));
}

/// The real area of a patch of elements on a flat, as a radius sqrt(A / pi): each
/// element with force[i] > 0 in a Hertz contact of its own radius under its own
/// force, A the sum of their pi a_i^2 (the real-contact mapping of a DEM patch).
inline double real_patch_radius(const std::vector<double>& force, const std::vector<double>& radius,
                                double e_star) {
    double sum = 0.0;
    for (std::size_t i = 0; i < force.size(); ++i)
        if (force[i] > 0) {
            const double a = hertz_radius(force[i], radius[i], e_star);
            sum += a * a;
        }
    return std::sqrt(sum);
}

} // namespace abrade::thermal
