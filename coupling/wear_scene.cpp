#include "coupling/wear_scene.hpp"

#include "core/errors.hpp"
#include "core/progress.hpp"
#include "core/series_table.hpp"
#include "core/stop_signal.hpp"
#include "coupling/thermal_scene.hpp"
#include "coupling/wear_checkpoint.hpp"
#include "mechanics/integrator.hpp"
#include "mechanics/time_step.hpp"
#include "mechanics/wear_contacts.hpp"
#include "thermal/property_table.hpp"
#include "viz/results_file.hpp"
#include "viz/vtk_series.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

namespace abrade::coupling {

namespace {
bool has(const std::vector<std::string>& effects, const std::string& e) {
    return std::find(effects.begin(), effects.end(), e) != effects.end();
}
using namespace mechanics;
} // namespace

bool is_mechanical(const std::string& e) {
    return e == "beams" || e == "failure" || e == "plane_contact" || e == "friction" ||
           e == "pair_contact" || e == "adhesion" || e == "load" || e == "two_zone" ||
           e == "temperature_stiffness" || e == "temperature_strength" || e == "contact_flux" ||
           e == "friction_heating" || e == "contact_conduction";
}

void check_wear_keys(const core::CaseFile& c, const core::Shape& shape,
                     const std::vector<std::string>& effects) {
    auto need = [&](const char* effect, const char* needed, const char* why) {
        if (has(effects, effect) && !has(effects, needed))
            c.fail("effects.list", std::string("effect '") + effect + "' needs effect '" + needed +
                                       "' (" + why + ")");
    };
    need("failure", "beams", "only beams break");
    need("two_zone", "beams", "zones set beam properties");
    need("friction", "plane_contact", "friction acts on elements touching the workpiece");
    need("adhesion", "pair_contact", "adhesion acts between elements in contact");
    need("temperature_stiffness", "beams", "it sets the beams' E_mu");
    need("temperature_strength", "failure", "it sets the beams' strength");
    need("temperature_stiffness", "conduction", "it needs the elements' temperatures");
    need("temperature_strength", "conduction", "it needs the elements' temperatures");
    need("contact_flux", "plane_contact", "heat enters where elements touch the workpiece");
    need("friction_heating", "plane_contact", "friction power comes from the contact forces");
    need("contact_flux", "conduction", "heat has nowhere to go");
    need("contact_conduction", "pair_contact", "it conducts through the element contacts");
    need("contact_conduction", "conduction", "it is a path of heat conduction");
    need("friction_heating", "conduction", "heat has nowhere to go");
    for (const char* e : {"temperature_stiffness", "temperature_strength"})
        if (has(effects, "two_zone") && has(effects, e))
            c.fail("effects.list", std::string("effect 'two_zone' and effect '") + e +
                                       "' both set the beams' properties: choose one mode");
    if (has(effects, "temperature_strength")) {
        const auto t = c.reals("micro.failure_stress_temperatures");
        const auto v = c.reals("micro.failure_stress_values");
        if (t.size() != v.size())
            c.fail("micro.failure_stress_values",
                   "expected one value per micro.failure_stress_temperatures entry");
        for (size_t k = 1; k < t.size(); ++k)
            if (!(t[k] > t[k - 1]))
                c.fail("micro.failure_stress_temperatures", "temperatures must increase");
    }
    if (has(effects, "temperature_stiffness") &&
        c.reals("material.youngs_modulus").size() != c.reals("material.temperatures").size())
        c.fail("material.youngs_modulus", "expected one value per material.temperatures entry");
    if (has(effects, "two_zone") && !c.has("sets.zone_height"))
        c.fail("effects.list", "effect 'two_zone' needs sets.zone_height (the height h_iso)");
    if (has(effects, "load") && !std::isfinite(shape.top_height()))
        c.fail("effects.list", "effect 'load' needs a body with a flat top (pressure surface)");
}

double cap_height_for_volume(double r, double v) {
    double h = std::sqrt(v / (kPi * r)); // small cap: v ~ pi h^2 r
    for (int it = 0; it < 50; ++it) {
        const double f = kPi * h * h * (3 * r - h) / 3 - v, df = kPi * (2 * h * r - h * h);
        if (df <= 0) break;
        h -= f / df;
    }
    return h;
}

namespace {

// The scene's state and its steps. Everything a step changes is a member, so a
// checkpoint can hold it and a restart can put it back.
class WearScene {
  public:
    WearScene(const core::CaseFile& c, core::Body& body, const std::vector<std::string>& effects);
    void restore(const WearCheckpoint& k, const std::filesystem::path& from);
    WearCheckpoint snapshot() const;
    /// Runs to t_end or to a stop signal; returns the signal (0: ran to the end).
    int run(const WearSceneIo& io);
    nlohmann::json measures() const;

  private:
    bool has_effect(const std::string& e) const { return has(effects_, e); }
    /// The effects, sorted, comma separated: what a checkpoint must match.
    std::string joined_effects() const {
        std::string out;
        for (const auto& e : effects_)
            out += (out.empty() ? "" : ",") + e;
        return out;
    }
    void update_beams();
    void heat_input();
    void contact_conductance();
    void forces();
    void tear_off(double t);
    void guard(long step, double t);
    void escape();
    std::vector<double> series_row(double t);
    void output(double t);
    bool coupling_boundary(long step) const {
        return !cvode_ || step % interval_ == 0 || step == n_steps_;
    }

    const core::CaseFile& c_;
    core::Body& body_;
    std::vector<std::string> effects_;
    Index n_;
    double rho_mu_ = 0.0;
    ElementState s_;
    std::unique_ptr<CohesiveBeams> beams_;
    std::unique_ptr<WearContacts> contacts_;
    std::optional<ThermalScene> thermal_;
    std::unique_ptr<thermal::TemperatureSolver> cvode_; ///< CVODE or explicit
    long interval_ = 1;
    std::vector<double> e_table_t_;
    std::optional<thermal::PropertyTable> e_macro_, sigma_table_;
    std::vector<double> power_;
    std::vector<Vec3> load_;
    double total_load_ = 0.0;
    CriticalStep crit_{};
    double dt_ = 0.0, t_end_ = 0.0, dt_out_ = 0.0;
    long n_steps_ = 0;
    std::vector<unsigned char> third_, had_beams_, escaped_;
    Vec3 centre0_ = Vec3::Zero();
    double escape_distance_ = kInf, escaped_energy_ = 0.0;
    Index escaped_count_ = 0, without_beams_ = 0;
    long inject_nan_step_ = -1; ///< test hook ABRADE_TEST_INJECT_NAN=STEP
    double energy_in_ = 0.0;
    Index conducting_contacts_max_ = 0;
    double stored0_ = 0.0; ///< elastic energy in the contacts at t = 0 (packing overlaps)
    std::vector<int> intact_;
    core::FieldRegistry fields_;
    core::SeriesTable series_;
    std::optional<viz::VtkSeries> vtk_;
    std::optional<viz::ResultsFile> results_;
    std::ofstream csv_;
    // Where the run is and its measures.
    long step_ = 0, next_out_ = 1;
    double wear_volume_ = 0.0, onset_ = -1.0, work_ = 0.0, max_height_ = 0.0, last_energy_ = kInf,
           peak_ = 0.0;
    Index third_count_ = 0, broken_ = 0;
    double thermal_s_ = 0.0, loop_s_ = 0.0, setup_s_ = 0.0;
    std::string restarted_from_;
    long restart_step_ = 0;
    std::string checkpoint_;
};

WearScene::WearScene(const core::CaseFile& c, core::Body& body,
                     const std::vector<std::string>& effects)
    : c_(c), body_(body), effects_(effects), n_(body.elements.size()) {
    const auto t_start = std::chrono::steady_clock::now();
    // The body touches the workpiece at t = 0.
    double lowest = kInf;
    for (Index i = 0; i < n_; ++i)
        lowest = std::min(lowest, body.elements.position[i].z() - body.elements.radius[i]);
    for (auto& p : body.elements.position)
        p.z() -= lowest;

    double volume = 0.0;
    for (Index i = 0; i < n_; ++i)
        volume += body.elements.volume(i);
    rho_mu_ = c.real("micro.total_mass") / volume;
    s_ = ElementState::at_rest(body.elements, rho_mu_);

    const bool two_zone = has_effect("two_zone");
    std::vector<unsigned char> bottom(static_cast<size_t>(n_), 0);
    if (two_zone)
        for (const Index i : body.sets.get("bottom_zone"))
            bottom[i] = 1;
    if (has_effect("beams")) {
        beams_ = std::make_unique<CohesiveBeams>(body.beams, body.elements,
                                                 BeamSection{c.real("micro.radius_ratio"),
                                                             c.real("micro.youngs_modulus"),
                                                             c.real("micro.poisson")});
        const double strength = c.real("micro.failure_constant") * c.real("micro.failure_stress");
        for (Index k = 0; k < beams_->size(); ++k) {
            // Two-zone: a beam is in the bottom zone when both its ends are.
            const bool hot = two_zone && bottom[beams_->first()[k]] && bottom[beams_->second()[k]];
            if (hot) beams_->set_youngs_modulus(k, c.real("micro.youngs_modulus_hot"));
            const bool breakable = has_effect("failure") && (!two_zone || hot);
            beams_->set_strength(k, breakable ? strength : kInf);
        }
    }
    ContactParams cp;
    cp.stiffness = c.real("contact.stiffness");
    cp.restitution = c.real("contact.restitution");
    cp.friction = c.real("contact.friction");
    cp.friction_third = c.real("contact.friction_third_body");
    cp.adhesion = c.real("contact.adhesion");
    cp.adhesion_plane = c.real("contact.adhesion_workpiece");
    cp.adhesion_range = c.real("contact.adhesion_range");
    contacts_ = std::make_unique<WearContacts>(body.elements.radius, cp,
                                               has_effect("plane_contact"), has_effect("friction"),
                                               has_effect("pair_contact"), has_effect("adhesion"));

    // Heat, when the scene asks for it: built on the shifted body.
    if (has_effect("conduction")) {
        thermal_.emplace(build_thermal_scene(c, body, effects_));
        if (beams_) thermal_->network->set_broken(beams_->broken());
        cvode_ = thermal_->make_solver(
            std::vector<double>(static_cast<size_t>(n_), thermal_->initial), 0.0);
        power_.assign(static_cast<size_t>(n_), 0.0);
        peak_ = thermal_->initial;
    }
    interval_ = c.integer("coupling.interval");
    // Temperature to beam properties (MODEL.md section 4, continuous mode).
    for (const double x : c.reals("material.temperatures"))
        e_table_t_.push_back(x + kZeroCelsius);
    if (has_effect("temperature_stiffness"))
        e_macro_.emplace(e_table_t_, c.reals("material.youngs_modulus"));
    if (has_effect("temperature_strength")) {
        std::vector<double> t;
        for (const double x : c.reals("micro.failure_stress_temperatures"))
            t.push_back(x + kZeroCelsius);
        sigma_table_.emplace(t, c.reals("micro.failure_stress_values"));
    }

    // Load on the pressure surface, shared equally; those elements are held in x, y
    // and rotation (the rigid wheel).
    load_.assign(static_cast<size_t>(n_), Vec3::Zero());
    if (has_effect("load")) {
        const auto& ps = body.sets.get("pressure_surface");
        const double r_ps = c.real_if("load.pressure_radius").value_or(body.shape.top_radius());
        total_load_ = c.real("load.pressure") * kPi * r_ps * r_ps;
        for (const Index i : ps) {
            load_[i] = Vec3(0, 0, -total_load_ / static_cast<double>(ps.size()));
            s_.fixed[i] = FixX | FixY | FixRotation;
        }
    }

    crit_ = critical_time_step(s_, beams_.get(), cp.stiffness);
    dt_ = c.real_if("run.dt").value_or(c.real("run.dt_factor") * crit_.dt);
    if (dt_ > crit_.dt)
        std::cerr << "abrade: warning: time step " << dt_ << " s is above the critical estimate "
                  << crit_.dt << " s (element " << crit_.element << ")\n";
    t_end_ = c.real("run.t_end");
    n_steps_ = static_cast<long>(std::ceil(t_end_ / dt_ - 1e-9));
    dt_out_ = c.real("run.output_interval");

    third_.assign(static_cast<size_t>(n_), 0);
    had_beams_.assign(static_cast<size_t>(n_), 0);
    intact_.assign(static_cast<size_t>(n_), 0);
    if (beams_)
        for (Index k = 0; k < beams_->size(); ++k) {
            ++intact_[beams_->first()[k]];
            ++intact_[beams_->second()[k]];
        }
    for (Index i = 0; i < n_; ++i) {
        had_beams_[i] = intact_[i] > 0;
        if (beams_ && !had_beams_[i]) ++without_beams_;
    }
    escaped_.assign(static_cast<size_t>(n_), 0);
    {
        Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
        for (const Vec3& p : body.elements.position) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        centre0_ = 0.5 * (lo + hi);
        const double d = c.real("run.escape_distance");
        escape_distance_ = d > 0 ? d : 10.0 * (hi - lo).norm();
    }
    if (const char* nan = std::getenv("ABRADE_TEST_INJECT_NAN")) inject_nan_step_ = std::atol(nan);

    // Published fields: what this scene computes, nothing else.
    using core::FieldLocation;
    fields_.publish(
        {"velocity",
         "m/s",
         FieldLocation::Element,
         3,
         [this] { return std::span<const double>(s_.v.data()->data(), 3 * s_.v.size()); },
         {}});
    // Eigen keeps a quaternion as (x, y, z, w).
    fields_.publish(
        {"orientation",
         "-",
         FieldLocation::Element,
         4,
         [this] { return std::span<const double>(s_.q.data()->coeffs().data(), 4 * s_.q.size()); },
         {}});
    fields_.publish(
        {"angular_velocity",
         "rad/s",
         FieldLocation::Element,
         3,
         [this] { return std::span<const double>(s_.w.data()->data(), 3 * s_.w.size()); },
         {}});
    if (cvode_)
        fields_.publish({"temperature",
                         "K",
                         FieldLocation::Element,
                         1,
                         [this] { return std::span<const double>(cvode_->temperatures()); },
                         {}});
    fields_.publish({"third_body", "-", FieldLocation::Element, 1, {}, [this] {
                         return std::span<const unsigned char>(third_);
                     }});
    if (beams_) {
        fields_.publish({"von_mises",
                         "Pa",
                         FieldLocation::Beam,
                         1,
                         [this] { return std::span<const double>(beams_->von_mises()); },
                         {}});
        fields_.publish({"normal_stress",
                         "Pa",
                         FieldLocation::Beam,
                         1,
                         [this] { return std::span<const double>(beams_->normal_stress()); },
                         {}});
        fields_.publish({"shear_stress",
                         "Pa",
                         FieldLocation::Beam,
                         1,
                         [this] { return std::span<const double>(beams_->shear_stress()); },
                         {}});
        fields_.publish({"broken", "-", FieldLocation::Beam, 1, {}, [this] {
                             return std::span<const unsigned char>(beams_->broken());
                         }});
        fields_.publish({"break_time",
                         "s",
                         FieldLocation::Beam,
                         1,
                         [this] { return std::span<const double>(beams_->break_time()); },
                         {}});
    }

    std::vector<core::SeriesColumn> cols{{"time", "s", "time_s"},
                                         {"wear_volume", "m^3", "wear_volume_mm3", 1e9},
                                         {"wear_height", "m", "wear_height_um", 1e6},
                                         {"third_body_count", "-", "third_body_count"},
                                         {"broken_beams", "-", "broken_beams"},
                                         {"touching_elements", "-", "touching_elements"},
                                         {"kinetic_energy", "J", "kinetic_energy_J"},
                                         {"escaped_elements", "-", "escaped_elements"}};
    if (cvode_) {
        cols.push_back({"peak_temperature", "K", "peak_temperature_C", 1.0, -kZeroCelsius});
        cols.push_back({"isotherm_200C_height", "m", "isotherm_200C_height_um", 1e6});
    }
    series_ = core::SeriesTable(std::move(cols));
    setup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
}

void WearScene::update_beams() {
    if (!beams_ || !cvode_ || (!e_macro_ && !sigma_table_)) return;
    const auto& temp = cvode_->temperatures();
    const double e_room = c_.real("micro.youngs_modulus");
    const double constant_c = c_.real("micro.failure_constant");
    for (Index k = 0; k < beams_->size(); ++k) {
        const double tk = 0.5 * (temp[beams_->first()[k]] + temp[beams_->second()[k]]);
        if (e_macro_)
            beams_->set_youngs_modulus(k,
                                       e_room * (*e_macro_)(tk) / (*e_macro_)(e_table_t_.front()));
        if (sigma_table_) {
            const double sf = (*sigma_table_)(tk);
            beams_->set_strength(k, std::isfinite(sf) ? constant_c * sf : kInf);
        }
    }
}

// Heat input of one coupling interval from the contacts at its start.
void WearScene::heat_input() {
    const bool contact_flux = has_effect("contact_flux");
    const bool friction_heat = has_effect("friction_heating");
    if (!contact_flux && !friction_heat) return;
    const auto& fn = contacts_->plane_normal_force();
    const double q = c_.real("thermal.contact_flux");
    const double share = (1.0 - c_.real("thermal.heat_partition")) *
                         c_.real("thermal.macro_friction") * c_.real("workpiece.speed");
    for (Index i = 0; i < n_; ++i) {
        power_[i] = 0.0;
        if (fn[i] <= 0) continue;
        const double r = body_.elements.radius[i];
        if (contact_flux) power_[i] += q * kPi * r * r;
        if (friction_heat) power_[i] += share * fn[i];
    }
    thermal_->network->set_power(power_);
}

// Contacts that conduct over the next interval (effect contact_conduction): every
// touching pair no intact beam joins, contact radius a = sqrt(R_eff overlap).
void WearScene::contact_conductance() {
    if (!has_effect("contact_conduction")) return;
    std::vector<thermal::ThermalNetwork::ContactPair> pairs;
    for (const auto& t : contacts_->touching_pairs(s_, beams_.get()))
        pairs.push_back({t.i, t.j, std::sqrt(t.r_eff * t.overlap)});
    thermal_->network->set_contacts(pairs);
    conducting_contacts_max_ = std::max(conducting_contacts_max_, thermal_->network->contacts());
}

void WearScene::forces() {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n_; ++i) {
        s_.f[i] = load_[i];
        s_.torque[i].setZero();
    }
    if (beams_) beams_->add_forces(s_);
    contacts_->add_forces(s_, third_, beams_.get());
}

void WearScene::tear_off(double t) {
    const std::vector<Index> now = beams_->apply_failure(t);
    broken_ += static_cast<Index>(now.size());
    for (const Index k : now) {
        for (const Index e : {beams_->first()[k], beams_->second()[k]}) {
            if (--intact_[e] == 0 && had_beams_[e] && !third_[e]) {
                third_[e] = 1;
                ++third_count_;
                wear_volume_ += body_.elements.volume(e);
                max_height_ = std::max(max_height_,
                                       body_.elements.position[e].z() + body_.elements.radius[e]);
                s_.fixed[e] = 0; // a torn-off element is free
                if (onset_ < 0) onset_ = t;
            }
        }
    }
}

// An element that has flown off leaves the computation cleanly: frozen where it is
// (no velocity, every degree of freedom held), its kinetic energy booked, counted.
void WearScene::escape() {
    for (Index i = 0; i < n_; ++i) {
        if (escaped_[i] || (s_.x[i] - centre0_).norm() <= escape_distance_) continue;
        escaped_[i] = 1;
        ++escaped_count_;
        escaped_energy_ +=
            0.5 * (s_.mass[i] * s_.v[i].squaredNorm() + s_.inertia[i] * s_.w[i].squaredNorm());
        s_.v[i].setZero();
        s_.w[i].setZero();
        s_.fixed[i] = FixX | FixY | FixZ | FixRotation;
    }
}

// Every step: each number of the state is finite (caught in the step it appears,
// naming the field and the element). Every 10 steps: the energy balance against the
// work of the load.
void WearScene::guard(long step, double t) {
    auto fail_if = [&](bool bad, const char* field, Index i, const Vec3& value) {
        if (!bad) return;
        std::ostringstream os;
        os << "non-finite " << field << " (" << value.x() << ", " << value.y() << ", " << value.z()
           << ") of element " << i << " at t = " << t << " s (step " << step << ")";
        throw NumericalError(os.str());
    };
    double load_power = 0.0;
    for (Index i = 0; i < n_; ++i) {
        fail_if(!s_.f[i].allFinite(), "force", i, s_.f[i]);
        fail_if(!s_.torque[i].allFinite(), "torque", i, s_.torque[i]);
        fail_if(!s_.x[i].allFinite(), "position", i, s_.x[i]);
        fail_if(!s_.v[i].allFinite(), "velocity", i, s_.v[i]);
        fail_if(!s_.w[i].allFinite(), "angular velocity", i, s_.w[i]);
        load_power += load_[i].dot(s_.v[i]);
    }
    work_ += dt_ * std::abs(load_power);
    if (step % 10 != 0 && step != n_steps_) return;
    const double ke = s_.kinetic_energy();
    Index worst = 0;
    for (Index i = 0; i < n_; ++i)
        if (s_.mass[i] * s_.v[i].squaredNorm() > s_.mass[worst] * s_.v[worst].squaredNorm())
            worst = i;
    const double strain = beams_ ? beams_->strain_energy(s_) : 0.0;
    // Friction and contacts can only feed so much: an explicit instability grows
    // without bound, far past what the load has done.
    const double bound = 100.0 * (work_ + stored0_ + total_load_ * 1e-6) + 1e-9;
    // An explicit instability grows geometrically: a thousandfold rise over ten
    // steps above a floor is not physics.
    const double floor = 1e-3 * total_load_ * body_.report.mean_radius + 1e-15;
    const bool runaway = ke + strain > floor && ke + strain > 1e3 * last_energy_;
    last_energy_ = ke + strain;
    if (!std::isfinite(ke) || ke + strain > bound || runaway) {
        std::ostringstream os;
        os << "unstable integration: mechanical energy " << ke + strain << " J ("
           << (runaway ? "a thousandfold rise in ten steps" : "over 100x the work done")
           << ", work of the load " << work_ << " J, stored at the start " << stored0_
           << " J) at t = " << t << " s (step " << step << ", dt " << dt_
           << " s, critical estimate " << crit_.dt << " s); fastest element " << worst << " at ("
           << s_.x[worst].transpose() << ") m";
        throw NumericalError(os.str());
    }
}

std::vector<double> WearScene::series_row(double t) {
    const double h =
        (body_.shape.kind == core::ShapeKind::HalfSphere ||
         body_.shape.kind == core::ShapeKind::Cap || body_.shape.kind == core::ShapeKind::Sphere)
            ? cap_height_for_volume(body_.shape.radius, wear_volume_)
            : 0.0;
    std::vector<double> row{t,
                            wear_volume_,
                            h,
                            static_cast<double>(third_count_),
                            static_cast<double>(broken_),
                            static_cast<double>(contacts_->touching()),
                            s_.kinetic_energy(),
                            static_cast<double>(escaped_count_)};
    if (cvode_) {
        const auto& temp = cvode_->temperatures();
        const double now = *std::max_element(temp.begin(), temp.end());
        peak_ = std::max(peak_, now);
        row.push_back(now);
        row.push_back(isotherm_height(body_, temp, 200.0 + kZeroCelsius,
                                      beams_ ? &beams_->broken() : nullptr));
    }
    return row;
}

void WearScene::output(double t) {
    series_.add_row(series_row(t));
    series_.write_csv_row(csv_, series_.rows() - 1);
    csv_.flush();
    // The force kernel keeps no stresses; the published beam fields ask for them.
    if (beams_ && (vtk_ || results_)) beams_->update_stress(s_);
    if (vtk_) vtk_->write(t, body_, fields_, s_.x);
    if (results_) results_->write_step(step_, t, dt_, fields_, s_.x);
}

WearCheckpoint WearScene::snapshot() const {
    WearCheckpoint k;
    k.body_hash =
        body_hash(body_.elements.radius, body_.elements.position, body_.beams.i, body_.beams.j);
    k.effects = joined_effects();
    k.dt = dt_;
    k.step = step_;
    k.time = static_cast<double>(step_) * dt_;
    k.next_output = next_out_;
    k.x = s_.x;
    k.v = s_.v;
    k.w = s_.w;
    k.f = s_.f;
    k.torque = s_.torque;
    k.q = s_.q;
    k.fixed = s_.fixed;
    k.third = third_;
    k.escaped = escaped_;
    k.intact = intact_;
    if (beams_) {
        k.broken = beams_->broken();
        k.break_time = beams_->break_time();
        k.youngs_modulus = beams_->youngs_modulus();
        k.strength = beams_->strength();
    }
    k.x_at_rebuild = contacts_->positions_at_rebuild();
    k.rebuilds = contacts_->rebuilds();
    if (cvode_) {
        k.temperature = cvode_->temperatures();
        k.power = power_;
        k.cvode = cvode_->stats();
        k.energy_in = energy_in_;
    }
    k.wear_volume = wear_volume_;
    k.onset = onset_;
    k.work = work_;
    k.max_height = max_height_;
    k.last_energy = last_energy_;
    k.peak = peak_;
    k.third_count = third_count_;
    k.broken_count = broken_;
    k.escaped_count = escaped_count_;
    k.escaped_energy = escaped_energy_;
    k.stored0 = stored0_;
    k.conducting_contacts_max = conducting_contacts_max_;
    k.series = series_;
    if (vtk_) k.vtk_times = vtk_->times();
    return k;
}

void WearScene::restore(const WearCheckpoint& k, const std::filesystem::path& from) {
    auto refuse = [&](const std::string& why) { throw InputError(from.string(), 0, why); };
    if (k.body_hash !=
        body_hash(body_.elements.radius, body_.elements.position, body_.beams.i, body_.beams.j))
        refuse("restart: the checkpoint was written for another body (packing keys differ)");
    const std::string effects = joined_effects();
    if (k.effects != effects)
        refuse("restart: the checkpoint's effects [" + k.effects + "] differ from the case's [" +
               effects + "]");
    if (k.dt != dt_) {
        std::ostringstream os;
        os.precision(17);
        os << "restart: the checkpoint's time step " << k.dt << " s differs from the case's " << dt_
           << " s (keep run.dt / run.dt_factor)";
        refuse(os.str());
    }
    if (k.step > n_steps_) refuse("restart: the checkpoint is past run.t_end");
    const auto ne = static_cast<size_t>(n_);
    const bool elements_ok = k.x.size() == ne && k.v.size() == ne && k.w.size() == ne &&
                             k.f.size() == ne && k.torque.size() == ne && k.q.size() == ne &&
                             k.fixed.size() == ne && k.third.size() == ne &&
                             k.intact.size() == ne && k.escaped.size() == ne;
    const auto nb = beams_ ? static_cast<size_t>(beams_->size()) : 0;
    const bool beams_ok = !beams_ || (k.broken.size() == nb && k.break_time.size() == nb &&
                                      k.youngs_modulus.size() == nb && k.strength.size() == nb);
    const bool heat_ok = !cvode_ || (k.temperature.size() == ne && k.power.size() == ne);
    if (!elements_ok || !beams_ok || !heat_ok ||
        k.series.values().size() % series_.columns().size() != 0)
        refuse("restart: the checkpoint's arrays do not match this scene");

    step_ = k.step;
    next_out_ = k.next_output;
    s_.x = k.x;
    s_.v = k.v;
    s_.w = k.w;
    s_.f = k.f;
    s_.torque = k.torque;
    s_.q = k.q;
    s_.fixed = k.fixed;
    third_ = k.third;
    escaped_ = k.escaped;
    intact_ = k.intact;
    if (beams_) {
        beams_->restore_failure(k.broken, k.break_time);
        for (Index b = 0; b < beams_->size(); ++b) {
            beams_->set_youngs_modulus(b, k.youngs_modulus[b]);
            beams_->set_strength(b, k.strength[b]);
        }
    }
    contacts_->restore_list(k.x_at_rebuild, k.rebuilds, beams_.get());
    if (cvode_) {
        power_ = k.power;
        thermal_->network->set_power(power_);
        cvode_ = thermal_->make_solver(k.temperature, k.time);
        contact_conductance(); // from the restored positions and list, as at the boundary
        cvode_->add_prior_stats(k.cvode);
        energy_in_ = k.energy_in;
    }
    wear_volume_ = k.wear_volume;
    onset_ = k.onset;
    work_ = k.work;
    max_height_ = k.max_height;
    last_energy_ = k.last_energy;
    peak_ = k.peak;
    third_count_ = static_cast<Index>(k.third_count);
    broken_ = static_cast<Index>(k.broken_count);
    escaped_count_ = static_cast<Index>(k.escaped_count);
    escaped_energy_ = k.escaped_energy;
    stored0_ = k.stored0;
    conducting_contacts_max_ = static_cast<Index>(k.conducting_contacts_max);
    series_.set_values(k.series.values());
    restarted_from_ = std::filesystem::absolute(from).string();
    restart_step_ = k.step;
}

int WearScene::run(const WearSceneIo& io) {
    const bool restarted = !restarted_from_.empty();
    if (io.vtk) {
        vtk_.emplace(io.out / "vtk");
        if (restarted) vtk_->resume(io.vtk_times);
    }
    if (io.results_h5) results_.emplace(io.out / "results.h5", body_, restarted ? step_ : -1);
    csv_.open(io.out / "series.csv");
    csv_.precision(10);
    series_.write_csv_header(csv_);
    for (size_t r = 0; r < series_.rows(); ++r)
        series_.write_csv_row(csv_, r);
    const auto checkpoint = [&] {
        checkpoint_ = std::filesystem::absolute(io.out / "checkpoint.h5").string();
        save_checkpoint(snapshot(), checkpoint_);
    };
    if (!restarted) {
        stored0_ = contacts_->elastic_energy(s_, beams_.get());
        forces();
        heat_input();
        contact_conductance();
        update_beams();
        output(0.0);
    }
    core::Progress progress("wear", io.quiet);
    const double ckpt_dt = c_.real("output.checkpoint_interval");
    double next_ckpt =
        ckpt_dt > 0 ? (std::floor(static_cast<double>(step_) * dt_ / ckpt_dt) + 1) * ckpt_dt : kInf;
    int stopped = 0;
    const auto t_loop = std::chrono::steady_clock::now();
    const long first = step_ + 1;
    try {
        for (long step = first; step <= n_steps_; ++step) {
            step_ = step;
            const double t = static_cast<double>(step) * dt_;
            const IntegratorSettings settings{dt_, 0.0};
            kick_drift(s_, settings);
            forces();
            if (step == inject_nan_step_)
                s_.f[n_ / 2].x() = std::numeric_limits<double>::quiet_NaN();
            kick(s_, settings);
            if (beams_ && has_effect("failure")) tear_off(t);
            // Staggered coupling: CVODE over the interval with the interval's heat input,
            // then the beams take the new temperatures.
            if (cvode_ && coupling_boundary(step)) {
                const auto t0 = std::chrono::steady_clock::now();
                // Heat that comes in over the interval: trapezoid of the boundary power
                // as CVODE sees it (the interval's sources, the beams broken by now).
                const double t_prev = cvode_->time();
                const double* temp = cvode_->temperatures().data();
                const double p0 = thermal_->network->boundary_power(temp);
                cvode_->advance(t);
                const double p1 = thermal_->network->boundary_power(temp);
                energy_in_ += 0.5 * (p0 + p1) * (t - t_prev);
                heat_input();
                contact_conductance();
                cvode_->reinit(); // the sources jumped: restart the BDF history
                update_beams();
                thermal_s_ +=
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            }
            guard(step, t);
            escape();
            const bool out_now =
                t >= static_cast<double>(next_out_) * dt_out_ - 0.5 * dt_ || step == n_steps_;
            // A stop request waits for the coupling boundary, where the state is whole.
            stopped = coupling_boundary(step) ? core::stop_requested() : 0;
            if (out_now || stopped) {
                output(t);
                if (out_now) ++next_out_;
                const double wall =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t_loop)
                        .count();
                std::ostringstream text;
                text.precision(3);
                text << "t = " << t * 1e3 << " ms, " << step << " steps, "
                     << static_cast<double>(step - first + 1) / std::max(wall, 1e-9) << " steps/s";
                progress.update(t / t_end_, text.str());
            }
            if (coupling_boundary(step) && t >= next_ckpt - 0.5 * dt_ && step < n_steps_) {
                checkpoint();
                next_ckpt = (std::floor(t / ckpt_dt) + 1) * ckpt_dt;
            }
            if (stopped) break;
        }
    } catch (const NumericalError&) {
        // What the run had stays readable: the series so far goes into results.h5.
        if (results_) results_->write_series(series_);
        throw;
    }
    checkpoint();
    if (results_) results_->write_series(series_);
    progress.done(stopped ? "(stopped by signal, checkpoint written)" : "");
    loop_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_loop).count();
    return stopped;
}

nlohmann::json WearScene::measures() const {
    body_.sets.set("third_body", [&] {
        std::vector<Index> v;
        for (Index i = 0; i < n_; ++i)
            if (third_[i]) v.push_back(i);
        return v;
    }());

    // Where beams broke: heights of broken beams (reference midpoints), and the cracks
    // inside the grain (broken beams whose two elements are both still grain).
    std::vector<double> heights;
    Index cracks = 0;
    if (beams_)
        for (Index k = 0; k < beams_->size(); ++k) {
            if (!beams_->broken()[k]) continue;
            const Index a = beams_->first()[k], b = beams_->second()[k];
            heights.push_back(0.5 *
                              (body_.elements.position[a].z() + body_.elements.position[b].z()));
            if (!third_[a] && !third_[b]) ++cracks;
        }
    std::sort(heights.begin(), heights.end());
    auto quantile = [&](double q) {
        return heights.empty()
                   ? 0.0
                   : 1e6 *
                         heights[static_cast<size_t>(q * static_cast<double>(heights.size() - 1))];
    };

    nlohmann::json m;
    m["broken_beam_height_um"] = {
        {"median", quantile(0.5)}, {"p90", quantile(0.9)}, {"max", quantile(1.0)}};
    m["cracks_in_grain"] = cracks;
    if (cvode_) {
        m["peak_temperature_C"] = peak_ - kZeroCelsius;
        m["isotherm_200C_height_um"] =
            1e6 * isotherm_height(body_, cvode_->temperatures(), 200.0 + kZeroCelsius,
                                  beams_ ? &beams_->broken() : nullptr);
        m["thermal_wall_s"] = thermal_s_;
        m["coupling_interval_steps"] = interval_;
        m["thermal_solver"] = thermal_->solver_name();
        m[thermal_->solver_name()] = to_json(cvode_->stats());
        // Energy balance of the heat: what came in against what is stored.
        const double stored =
            thermal_->network->enthalpy(cvode_->temperatures().data(), thermal_->initial);
        m["thermal_energy_in_J"] = energy_in_;
        m["enthalpy_J"] = stored;
        m["thermal_energy_balance_error"] =
            energy_in_ != 0.0 ? std::abs(stored - energy_in_) / std::abs(energy_in_) : 0.0;
    }
    if (has_effect("contact_conduction")) m["conducting_contacts_max"] = conducting_contacts_max_;
    m["escaped_elements"] = escaped_count_;
    m["escaped_kinetic_energy_J"] = escaped_energy_;
    m["contact_energy_at_start_J"] = stored0_;
    m["elements_without_beams"] = without_beams_;
    const double wear_h =
        series_.rows() > 0 ? series_.values()[(series_.rows() - 1) * series_.columns().size() + 2]
                           : 0.0;
    m["dt_s"] = dt_;
    m["dt_critical_estimate_s"] = crit_.dt;
    m["steps"] = step_;
    m["steps_planned"] = n_steps_;
    m["micro_density_kg_m3"] = rho_mu_;
    m["load_N"] = total_load_;
    m["wear_volume_mm3"] = wear_volume_ * 1e9;
    m["wear_height_um"] = 1e6 * wear_h;
    m["max_detached_height_um"] = 1e6 * max_height_;
    m["wear_onset_ms"] = onset_ < 0 ? nlohmann::json(nullptr) : nlohmann::json(onset_ * 1e3);
    m["third_body_count"] = third_count_;
    m["broken_beams"] = broken_;
    m["contact_rebuilds"] = contacts_->rebuilds();
    m["mechanics_wall_s"] = loop_s_ - thermal_s_;
    const double steps_run = static_cast<double>(step_ - restart_step_);
    m["element_steps_per_s"] =
        loop_s_ > thermal_s_ ? static_cast<double>(n_) * steps_run / (loop_s_ - thermal_s_) : 0.0;
    m["wear_setup_wall_s"] = setup_s_;
    m["checkpoint"] = checkpoint_;
    if (!restarted_from_.empty()) {
        m["restarted_from"] = restarted_from_;
        m["restart_step"] = restart_step_;
    }
    return m;
}

} // namespace

nlohmann::json run_wear_scene(const core::CaseFile& c, core::Body& body,
                              const std::vector<std::string>& effects, const WearSceneIo& io) {
    WearScene scene(c, body, effects);
    WearSceneIo actual = io;
    if (!io.restart.empty()) {
        const WearCheckpoint k = load_checkpoint(io.restart);
        scene.restore(k, io.restart);
        actual.vtk_times = k.vtk_times;
    }
    const int signal = scene.run(actual);
    nlohmann::json m = scene.measures();
    if (signal) m["stopped_by_signal"] = signal;
    return m;
}

} // namespace abrade::coupling
