#pragma once
// Heat sources and sinks of the conduction network (MODEL.md section 5), each a
// small value type the network sums into its right-hand side, its Jacobian
// diagonal and its boundary power, per element and in a fixed order (the order of
// the variant's alternatives), so a scene with one source adds exactly that
// source's term. A source is chosen by the effect that asks for it; the network
// never changes for a new one (add an alternative here).
//
// rate(e, T) is the power into element e (W) at temperature T; slope(e) is
// -d(rate)/dT (W/K), zero for a source that does not depend on T. A source with
// through_conduction heats only elements that can pass the heat on (at least one
// conducting link): a torn-off element or a rattler takes none, else it would heat
// without bound.
#include "core/types.hpp"

#include <variant>
#include <vector>

namespace abrade::thermal {

/// An imposed flux density q over elements with heated areas a_i: Q_i = q a_i.
struct ImposedFlux {
    static constexpr bool through_conduction = true;
    double q = 0.0;           ///< W/m2
    std::vector<double> area; ///< m2 per element
    double rate(Index e, double) const { return q * area[e]; }
    double slope(Index) const { return 0.0; }
};

/// Heat into the elements touching the workpiece, from their normal forces: the
/// power of each is set at every coupling boundary by `update`.
struct ContactPower {
    static constexpr bool through_conduction = true;
    std::vector<double> power; ///< W per element
    double rate(Index e, double) const { return power[e]; }
    double slope(Index) const { return 0.0; }
};

/// A flux density q over each touching element's pi R_i^2 (effect contact_flux).
struct ContactFlux : ContactPower {
    double q = 0.0; ///< W/m2
    std::vector<double> radius;
    void update(const std::vector<double>& normal_force) {
        power.assign(normal_force.size(), 0.0);
        for (size_t i = 0; i < normal_force.size(); ++i)
            if (normal_force[i] > 0) power[i] = q * kPi * radius[i] * radius[i];
    }
};

/// Friction power share * F_n,i into each touching element, share = (1 - R_w) mu s
/// (effect friction_heating).
struct FrictionHeating : ContactPower {
    double share = 0.0; ///< W/N
    void update(const std::vector<double>& normal_force) {
        power.assign(normal_force.size(), 0.0);
        for (size_t i = 0; i < normal_force.size(); ++i)
            if (normal_force[i] > 0) power[i] = share * normal_force[i];
    }
};

/// Convection h a_i (T_amb - T_i) from the exposed areas a_i.
struct Convection {
    static constexpr bool through_conduction = false;
    double h = 0.0;          ///< W/m2K
    double ambient = 293.15; ///< K
    std::vector<double> area;
    double rate(Index e, double t) const { return -(h * area[e] * (t - ambient)); }
    double slope(Index e) const { return h * area[e]; }
};

using HeatSource = std::variant<ImposedFlux, ContactFlux, FrictionHeating, Convection>;

} // namespace abrade::thermal
