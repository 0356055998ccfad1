#pragma once
// Heat conduction inside the DEM (MODEL.md section 5). One temperature per
// element; the energy balance
//     C_i(T_i) dT_i/dt = sum_j G_ij (T_j - T_i) + Q_i - h a_i (T_i - T_amb)
// (sources and sinks: heat_sources.hpp) with C_i = rho_M c_p(T_i) V_i from the REAL density and V_i
// each element's share of the body volume (the body volume spread over the elements in proportion
// to their own volumes), and G_ij = Kbar_ij A_th / L_ij through each intact beam, A_th = pi (r_th
// (R_i + R_j) / 2)^2, with Kbar_ij the mean of K over [T_i, T_j]: the heat flow is (A_th / L)
// (Phi(T_j) - Phi(T_i)), Phi = int K dT (Kirchhoff's transform), exact for a steady link whatever
// the drop across it. (K at the mean temperature is below that mean for the convex K(T) of alumina:
// 3 % for a beam spanning 550-950 C, as at the heated contact.) Elements of fixed temperature have
// dT/dt = 0.
#include "core/body.hpp"
#include "core/incidence.hpp"
#include "thermal/heat_sources.hpp"
#include "thermal/property_table.hpp"

#include <algorithm>
#include <span>
#include <vector>

namespace abrade::thermal {

struct Material {
    double density = 3900.0; ///< real density, kg/m3
    PropertyTable conductivity{{293.15, 473.15, 923.15}, {37.0, 20.0, 9.0}};        ///< W/mK
    PropertyTable heat_capacity{{293.15, 473.15, 923.15}, {780.0, 1046.0, 1225.0}}; ///< J/kgK
};

class ThermalNetwork {
  public:
    ThermalNetwork(const core::Body& body, Material material, double thermal_radius_ratio);

    Index size() const { return static_cast<Index>(volume_.size()); }
    /// Adds a heat source or sink (heat_sources.hpp); sources are summed in the order
    /// of HeatSource's alternatives, whatever the order they were added in.
    void add_source(HeatSource source);
    /// The source of type S, or null when the scene has none.
    template <class S> S* source() {
        for (HeatSource& h : sources_)
            if (auto* s = std::get_if<S>(&h)) return s;
        return nullptr;
    }
    template <class S> const S* source() const {
        return const_cast<ThermalNetwork*>(this)->source<S>();
    }
    /// Shorthands: an imposed flux density q over areas a_i; convection h a_i (T_amb - T_i).
    void set_flux(double q, std::vector<double> area) {
        add_source(ImposedFlux{q, std::move(area)});
    }
    void set_convection(double h, double ambient, std::vector<double> area) {
        add_source(Convection{h, ambient, std::move(area)});
    }
    /// Elements held at their current temperature.
    void set_fixed(const std::vector<Index>& elements);
    /// Whether any element is held at a temperature.
    bool any_fixed() const { return std::find(fixed_.begin(), fixed_.end(), 1) != fixed_.end(); }
    /// Beams that no longer conduct (broken); empty: all conduct.
    void set_broken(std::span<const unsigned char> broken) { broken_ = broken; }
    /// Element pairs in contact that conduct (effect contact_conduction), each with
    /// its contact radius a: G = 2 Kbar_ij a (Batchelor and O'Brien, a small dry
    /// contact between spheres of the same material). Replaces the previous set.
    struct ContactPair {
        Index i, j;
        double radius; ///< m, contact radius a
    };
    void set_contacts(const std::vector<ContactPair>& pairs);
    Index contacts() const { return static_cast<Index>(c_other_.size() / 2); }

    /// dT/dt. Uses a scratch buffer of the network (Phi per element), so one network
    /// is not to be evaluated from two threads at once (it parallelises inside).
    void rhs(const double* temperature, double* rate) const;
    /// The net power into each element (W): rhs times the capacity, before the
    /// division (0 for a held element). The explicit solver steps the enthalpy by it.
    void power(const double* temperature, double* power) const;
    /// Diagonal of d(rate)/dT with the coefficients frozen at T (for the preconditioner).
    void jacobian_diagonal(const double* temperature, double* diag) const;
    /// The Jacobian d(rate)/dT in compressed rows, coefficients (K, C) frozen at T:
    /// row e holds e itself, then its other ends by increasing index (a pair joined by
    /// a broken beam stays in the pattern with a zero, so breaking does not change
    /// it; contacts can). Replaces the three vectors' contents.
    void jacobian(const double* temperature, std::vector<Index>& row_start,
                  std::vector<Index>& column, std::vector<double>& value) const;
    /// Explicit stability limit of forward Euler at these temperatures: min C_i / sum G.
    double explicit_limit(const double* temperature) const;
    /// Heat stored above the reference temperature: sum V_i rho int_ref^T c_p.
    double enthalpy(const double* temperature, double reference) const;
    /// Net power conducted into the elements of `set` (sorted) from the others through
    /// the intact beams and the conducting contacts (W; a held set's heat exchange).
    double conduction_into(const double* temperature, const std::vector<Index>& set) const;
    struct BoundaryFlows {
        double net = 0.0; ///< power entering through the sources and sinks (W)
        double out = 0.0; ///< the part of it leaving, each element's and source's (W, <= 0)
    };
    BoundaryFlows boundary_flows(const double* temperature) const;
    /// The heat's books at these temperatures, the rates the solvers integrate
    /// alongside the temperatures (W): [0] the net boundary power, [1] the power
    /// conducted into the held elements (conduction_into the fixed ones; 0 without
    /// any), [2] the boundary power leaving (sinks: convection, the cut's sink).
    static constexpr int kBooks = 3;
    void book_rates(const double* temperature, double rate[kBooks]) const {
        const BoundaryFlows f = boundary_flows(temperature);
        rate[0] = f.net;
        rate[1] = fixed_list_.empty() ? 0.0 : conduction_into(temperature, fixed_list_, fixed_);
        rate[2] = f.out;
    }

    double capacity(Index i, double t) const {
        return material_.density * material_.heat_capacity(t) * volume_[i];
    }
    const std::vector<double>& volume() const { return volume_; }
    /// Effective conductance of beam k between temperatures ti and tj: its heat flow
    /// over (tj - ti).
    double conductance(Index k, double ti, double tj) const {
        return material_.conductivity.mean(ti, tj) * geometry_[k];
    }
    const Material& material() const { return material_; }
    /// True when the element has at least one conducting beam (an element without
    /// one, a rattler of the packing, exchanges heat only through its sources).
    bool connected(Index e) const {
        for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p)
            if (broken_.empty() || !broken_[inc_.beam[p]]) return true;
        return !c_offset_.empty() && c_offset_[e + 1] > c_offset_[e];
    }

  private:
    /// rhs (per_capacity) or power: one loop, so the two cannot drift apart.
    void flows(const double* temperature, double* out, bool per_capacity) const;
    /// -d(power)/dT of the sources at element e (W/K).
    double source_slope(Index e) const {
        double s = 0.0;
        for (const HeatSource& h : sources_)
            s += std::visit([&](const auto& src) { return src.slope(e); }, h);
        return s;
    }

    Material material_;
    std::vector<Index> i_, j_;
    std::vector<double> geometry_; ///< A_th / L per beam
    std::vector<double> volume_;
    core::Incidence inc_;
    std::vector<HeatSource> sources_;
    std::vector<unsigned char> fixed_;
    std::vector<Index> fixed_list_; ///< the held elements, sorted
    /// conduction_into with the set's membership flags given (`in`, per element).
    double conduction_into(const double* temperature, const std::vector<Index>& set,
                           const std::vector<unsigned char>& in) const;
    std::span<const unsigned char> broken_;
    /// Conducting contacts per element (both directions, other end in increasing
    /// order, so every element gathers in a fixed order): 2a of each.
    std::vector<Index> c_offset_, c_other_;
    std::vector<double> c_width_;
    mutable std::vector<double> phi_; ///< Phi(T_e) of the last rhs, scratch
};

/// Elements on each part of the shape's boundary: those whose surface comes within
/// half a mean radius of the part. Returns, per element, the area it exposes on the
/// given parts: each part's area shared over its surface elements in proportion to
/// R_i^2. Elements in `exclude` (for instance the heated ones) get none of it.
std::vector<double> exposed_area(const core::Body& body, const std::vector<std::string>& parts,
                                 const std::vector<Index>& exclude = {});

} // namespace abrade::thermal
