#pragma once
// Contact laws of the wear scene (MODEL.md section 3).
//
// Normal: linear spring kappa on the overlap with a dashpot from the coefficient of
// restitution e: c = 2 zeta sqrt(kappa m), zeta = -ln e / sqrt(pi^2 + ln^2 e)
// (m the element's mass against the plane, the reduced mass between elements).
// The normal force never pulls (adhesion is separate).
//
// Tangential Friction (the paper's law): an element touching the workpiece gets
// F_t = mu F_n along the workpiece's sliding direction; mu is mu_mu, or
// mu_third when the element belongs to the third body.
//
// Adhesion (the paper gives gamma without a formula; this is ours): a pair in
// which a third-body element takes part attracts with a constant force
// F_a = gamma kappa R_eff while its gap is below range * R_eff (overlap
// included), R_eff = R_i R_j / (R_i + R_j) (R_i against the plane). At rest a pair
// sits at an overlap F_a / kappa = gamma R_eff; pulled with more than F_a it lets
// go once the gap passes the range.
#include "mechanics/element_state.hpp"

#include <cmath>

namespace abrade::mechanics {

struct ContactParams {
    double stiffness = 1e6;       ///< kappa, N/m
    double restitution = 0.8;     ///< COR
    double friction = 0.7;        ///< mu_mu, element on workpiece
    double friction_third = 0.05; ///< when a third-body element takes part
    double adhesion = 1e-3;       ///< gamma, third body with grain and third body
    double adhesion_plane = 1e-4; ///< gamma, third body with workpiece
    double adhesion_range = 0.05; ///< cutoff gap / R_eff
    Vec3 sliding_direction = Vec3(1, 0, 0);

    double damping_ratio() const {
        const double l = std::log(restitution);
        return -l / std::sqrt(kPi * kPi + l * l);
    }
};

} // namespace abrade::mechanics
