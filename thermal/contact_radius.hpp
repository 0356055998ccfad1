#pragma once
// The radius a of a conducting contact between two elements (effect
// contact_conduction, G = 2 K a). A DEM contact's overlap follows its spring
// stiffness kappa, not the material's: sqrt(R_eff delta) is the area a soft spring
// gives, too large or too small for heat. The real-contact choice (as Kratos
// ThermalDEM's "real contact" models do) takes Hertz's radius for the force the
// spring carries: a = (3 F R_eff / 4 E*)^(1/3), F = kappa delta.
#include <cmath>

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

} // namespace abrade::thermal
