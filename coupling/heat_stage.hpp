#pragma once
// The thermal part of a scene (MODEL.md section 5): the conduction network with
// the sources and sinks the effects add, its time integrator (CVODE or explicit),
// the heat that came in, and the thermal measures (peak temperature, height of the
// 200 C isotherm).
#include "core/body.hpp"
#include "core/case_file.hpp"
#include "core/series_table.hpp"
#include "core/state_io.hpp"
#include "thermal/contact_radius.hpp"
#include "thermal/cvode_solver.hpp"
#include "thermal/thermal_network.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace abrade::coupling {

/// Validation of the [thermal] and [material] keys that needs no body (before packing).
void check_thermal_keys(const core::CaseFile& c, const core::Shape& shape);
/// The sets the [thermal] keys name exist in the body and are not empty.
void check_thermal_sets(const core::CaseFile& c, const core::Body& body);

/// The contact layer's temperature: the volume-weighted mean over the grain's elements
/// (not third body, not removed) whose lowest point is within `depth` of the lowest
/// one's. A field reading of the contact's heat, as a pyrometer's spot averages it:
/// unlike the hottest element's, it does not hang on which element tears off when.
double contact_layer_temperature(std::span<const Vec3> x, std::span<const double> radius,
                                 const std::vector<unsigned char>& fixed,
                                 const std::vector<unsigned char>& third,
                                 const std::vector<double>& temperature, double depth);

/// Highest point of the isotherm T = level, interpolated along the intact beams whose
/// ends straddle it (0 when no element reaches it); reference positions.
double isotherm_height(const core::Body& body, const std::vector<double>& temperature, double level,
                       const std::vector<unsigned char>* broken = nullptr);

class HeatStage final : public core::StateOwner {
  public:
    /// The network from [material] and [thermal], the held sets, the solver settings.
    HeatStage(const core::CaseFile& c, const core::Body& body);

    // What the effects add.
    void add_imposed_flux(const core::CaseFile& c, const core::Body& body);
    void add_convection(const core::CaseFile& c, const core::Body& body);
    /// The rest of the body beyond its flat top (effect cut_sink): the top's disc on a
    /// half-space at thermal.initial_temperature.
    void add_cut_sink(const core::Body& body);
    void add_source(thermal::HeatSource s) { network_->add_source(std::move(s)); }
    /// A set held at a temperature (K) from the start.
    void hold(const std::vector<Index>& set, double kelvin);
    bool contact_conduction = false;
    thermal::ContactRadius contact_radius; ///< contact.conduction_radius

    /// Once the sources are in: the solver at the initial temperature. broken: the
    /// beams that no longer conduct (empty without beams).
    void start(std::span<const unsigned char> broken);
    /// Advances to t, books the heat that came in (trapezoid of the boundary power
    /// as the solver saw it).
    void advance(double t);
    /// The contacts of the next interval: each touching element's normal force (N),
    /// and the conducting element pairs (contact_conduction).
    void set_contact_forces(const std::vector<double>& normal_force);
    /// Effect friction_heating: the friction's work per element (J) over the interval
    /// that ends at t, before advance(t) takes the temperatures over it.
    bool friction_heating() const;
    /// The explicit solver's step at the start temperatures (its fraction of the
    /// stability limit; s), 0 with CVODE.
    double explicit_step() const;
    void set_friction_work(const std::vector<double>& work, double t);
    /// Effect interface_limit: no touching element is heated past this (K), the
    /// workpiece's melting point; set before the run.
    void set_interface_limit(double kelvin) { interface_limit_ = kelvin; }
    /// At a coupling boundary of a scene with a third body: the peaks over the intact
    /// grain and over the third body, and the elements past the tables' last
    /// temperature (held at its properties there). fixed: the elements' held degrees
    /// of freedom; those removed from the scene (carried off) are left out.
    void track_peaks(const std::vector<unsigned char>& third,
                     const std::vector<unsigned char>& fixed);
    /// Before the run (a scene with mechanics): track_peaks will be called.
    void enable_peak_tracking() { past_tables_.assign(temperatures().size(), 0); }
    void set_contacts(const std::vector<thermal::ThermalNetwork::ContactPair>& pairs);
    /// The sources jumped: the solver restarts its history.
    void reinit() { solver_->reinit(); }

    const std::vector<double>& temperatures() const { return solver_->temperatures(); }
    double heat_into(const std::vector<Index>& set) const {
        return network_->conduction_into(temperatures().data(), set);
    }
    thermal::TemperatureSolver& solver() { return *solver_; }
    double initial() const { return initial_; }
    double wall_s() const { return wall_s_; }
    void add_wall_s(double s) { wall_s_ += s; }

    /// Series columns: peak_temperature, isotherm_200C_height, and with balance the
    /// heat in, the enthalpy and the solver's steps.
    static std::vector<core::SeriesColumn> columns(bool balance);
    /// fixed: the elements' flags, to leave the removed ones out of the peak.
    void add_row(std::vector<double>& row, const core::Body& body,
                 const std::vector<unsigned char>* broken, bool balance,
                 const std::vector<unsigned char>* fixed = nullptr);
    void add_measures(nlohmann::json& m, const core::Body& body,
                      const std::vector<unsigned char>* broken) const;

    std::string state_group() const override { return "thermal"; }
    void save(core::StateWriter& out) const override;
    void restore(const core::StateReader& in) override;

  private:
    std::unique_ptr<thermal::ThermalNetwork> network_;
    std::unique_ptr<thermal::TemperatureSolver> solver_;
    thermal::CvodeSettings cvode_;
    bool explicit_ = false;
    double explicit_fraction_ = 0.9; ///< thermal.explicit_fraction
    double initial_ = 293.15;        ///< K
    std::vector<Index> heated_;      ///< elements receiving the imposed flux
    std::vector<std::pair<std::vector<Index>, double>> held_; ///< sets and their K
    double heated_area_ = 0.0;                                ///< m2
    /// The heat in through the sources and sinks and the heat conducted into held
    /// elements (J), booked by the solver.
    double energy_in() const { return solver_->books()[0]; }
    double held_in() const { return solver_->books()[1]; }
    /// What left through the sinks (J, >= 0).
    double energy_out() const { return -solver_->books()[2]; }
    /// The temperatures at the run's start (held sets at their own) and their
    /// enthalpy above the initial temperature (J).
    std::vector<double> start_temperatures() const;
    double stored_at_start() const;
    double peak_ = 0.0, wall_s_ = 0.0;
    double peak_grain_ = 0.0, peak_third_ = 0.0; ///< K, with track_peaks
    std::vector<unsigned char> past_tables_;     ///< ever above the last table temperature
    Index conducting_max_ = 0;
    double interface_limit_ = kInf; ///< K, effect interface_limit
    void make_solver(std::vector<double> start, double t0);
    const char* solver_name() const { return explicit_ ? "explicit" : "cvode"; }
};

} // namespace abrade::coupling
