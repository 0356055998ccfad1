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
#include "thermal/property_table.hpp"

#include <algorithm>
#include <utility>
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

/// The friction's work into the grain (effect friction_heating): over a coupling
/// interval, (1 - R_w) times the work the applied friction did on each element
/// (|F_t| times the plane's speed, summed over the interval's steps), as a constant
/// power. An element that cannot pass heat on (no conducting link) gives its share to
/// the elements that can and touched during the interval, by their work; only when
/// none can is the heat lost, and counted (dropped). With a cap per element (effect
/// interface_limit: the power that would bring it to the workpiece's melting point by
/// the interval's end), an element takes at most its cap and the rest of its share
/// goes into the workpiece (counted: to_workpiece).
struct FrictionHeating : ContactPower {
    double partition = 0.0;    ///< 1 - R_w
    double heat = 0.0;         ///< J given to the elements so far
    double dropped = 0.0;      ///< J no conducting element could take
    double to_workpiece = 0.0; ///< J the caps passed to the workpiece
    /// work: J per element over the interval; conducts: 1 where the element can pass
    /// heat on; cap: W per element at most (null: no cap).
    void update(const std::vector<double>& work, double interval,
                const std::vector<unsigned char>& conducts,
                const std::vector<double>* cap = nullptr) {
        power.assign(work.size(), 0.0);
        if (!(interval > 0)) return;
        double total = 0.0, taking = 0.0;
        for (size_t i = 0; i < work.size(); ++i) {
            total += work[i];
            if (conducts[i]) taking += work[i];
        }
        if (total == 0) return;
        if (taking == 0) {
            dropped += partition * total;
            return;
        }
        const double scale = partition * total / (taking * interval);
        for (size_t i = 0; i < work.size(); ++i)
            if (conducts[i]) power[i] = scale * work[i];
        if (!cap) {
            heat += partition * total;
            return;
        }
        double taken = 0.0;
        for (size_t i = 0; i < work.size(); ++i) {
            power[i] = std::min(power[i], std::max(0.0, (*cap)[i]));
            taken += power[i];
        }
        heat += taken * interval;
        to_workpiece += partition * total - taken * interval;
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

/// The rest of a body beyond a cut (effect cut_sink): a half-space at the far
/// temperature T_0 touching the cut's disc of radius a. A disc at uniform temperature
/// T on a half-space of constant K conducts 4 K a (T - T_0) into it (the
/// constriction conductance, Carslaw and Jaeger 1959, section 8.2); with K(T), by the
/// Kirchhoff transform the network's conduction uses, 4 a (Phi(T) - Phi(T_0)), Phi
/// the antiderivative of K. Each element of the cut takes its area's share a_i / (pi
/// a^2) of it at its own temperature.
struct CutSink {
    static constexpr bool through_conduction = false;
    CutSink(std::vector<double> w, PropertyTable k, double t0)
        : weight(std::move(w)), conductivity(std::move(k)), far(t0),
          phi_far(conductivity.antiderivative(t0)) {}
    std::vector<double> weight; ///< 4 a_i / (pi a): m per element, 0 off the cut
    PropertyTable conductivity;
    double far;     ///< T_0, K
    double phi_far; ///< Phi(T_0)
    /// Off the cut (weight 0) no table lookup: the network asks every element.
    double rate(Index e, double t) const {
        return weight[e] == 0.0 ? 0.0 : -(weight[e] * (conductivity.antiderivative(t) - phi_far));
    }
    /// K at T_0 (alumina's K falls as it heats, so this bounds the true slope).
    double slope(Index e) const { return weight[e] * conductivity(far); }
};

using HeatSource = std::variant<ImposedFlux, ContactFlux, FrictionHeating, Convection, CutSink>;

} // namespace abrade::thermal
