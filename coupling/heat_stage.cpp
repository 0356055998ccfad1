#include "coupling/heat_stage.hpp"

#include "mechanics/element_state.hpp"
#include "thermal/explicit_solver.hpp"
#include "thermal/imposed_flux.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace abrade::coupling {

namespace {

thermal::PropertyTable table(const core::CaseFile& c, const std::string& key) {
    const auto t = c.reals("material.temperatures");
    const auto v = c.reals(key);
    if (v.size() != t.size())
        c.fail(key, "expected " + std::to_string(t.size()) +
                        " values, one per material.temperatures entry");
    std::vector<double> kelvin;
    for (const double x : t)
        kelvin.push_back(x + kZeroCelsius);
    try {
        return thermal::PropertyTable(kelvin, v);
    } catch (const std::invalid_argument& e) {
        c.fail("material.temperatures", e.what());
    }
}

std::string contact_part(const core::Shape& s) {
    switch (s.kind) {
    case core::ShapeKind::Disk:
        return "rim";
    case core::ShapeKind::Box:
    case core::ShapeKind::Cylinder:
        return "bottom";
    default:
        return "sphere";
    }
}

std::vector<std::string> curved_parts(const core::Shape& s) {
    std::vector<std::string> out;
    for (const auto& p : s.part_names())
        if (p == "sphere" || p == "rim" || p == "side") out.push_back(p);
    return out;
}

void check_part(const core::CaseFile& c, const std::string& key, const core::Shape& shape,
                const std::string& part) {
    const auto names = shape.part_names();
    if (std::find(names.begin(), names.end(), part) != names.end()) return;
    std::string list;
    for (const auto& n : names)
        list += (list.empty() ? "" : ", ") + n;
    c.fail(key, "shape '" + core::to_string(shape.kind) + "' has no boundary part '" + part +
                    "'; its parts: " + list);
}

nlohmann::json to_json(const thermal::SolverStats& st) {
    return {{"steps", st.steps},
            {"rhs_evals", st.rhs_evals},
            {"linear_iterations", st.linear_iterations},
            {"preconditioner_setups", st.preconditioner_setups},
            {"error_test_failures", st.error_test_failures},
            {"nonlinear_failures", st.nonlinear_failures}};
}

} // namespace

void check_thermal_keys(const core::CaseFile& c, const core::Shape& shape) {
    (void)table(c, "material.conductivity");
    (void)table(c, "material.heat_capacity");
    if (c.has("thermal.flux_part"))
        check_part(c, "thermal.flux_part", shape, c.string("thermal.flux_part"));
    for (const auto& p : c.strings("thermal.convective_parts"))
        check_part(c, "thermal.convective_parts", shape, p);
}

void check_thermal_sets(const core::CaseFile& c, const core::Body& body) {
    for (const std::string& name : c.strings("thermal.fixed_sets")) {
        if (!body.sets.has(name)) {
            std::string known;
            for (const auto& n : body.sets.names())
                known += (known.empty() ? "" : ", ") + n;
            c.fail("thermal.fixed_sets",
                   "no set named '" + name + "' (sets of this body: " + known + ")");
        }
        if (body.sets.get(name).empty())
            c.fail("thermal.fixed_sets", "set '" + name + "' is empty");
    }
}

double contact_layer_temperature(std::span<const Vec3> x, std::span<const double> radius,
                                 const std::vector<unsigned char>& fixed,
                                 const std::vector<unsigned char>& third,
                                 const std::vector<double>& temperature, double depth) {
    const auto grain = [&](size_t e) { return !third[e] && !mechanics::removed(fixed[e]); };
    double lowest = kInf;
    for (size_t e = 0; e < x.size(); ++e)
        if (grain(e)) lowest = std::min(lowest, x[e].z() - radius[e]);
    double sum = 0.0, volume = 0.0;
    for (size_t e = 0; e < x.size(); ++e)
        if (grain(e) && x[e].z() - radius[e] <= lowest + depth) {
            const double v = radius[e] * radius[e] * radius[e];
            sum += v * temperature[e];
            volume += v;
        }
    return volume > 0 ? sum / volume : std::numeric_limits<double>::quiet_NaN();
}

double isotherm_height(const core::Body& body, const std::vector<double>& t, double level,
                       const std::vector<unsigned char>* broken) {
    double top = 0.0;
    const auto& x = body.elements.position;
    for (Index k = 0; k < body.beams.size(); ++k) {
        if (broken && (*broken)[k]) continue;
        const Index a = body.beams.i[k], b = body.beams.j[k];
        const double ta = t[a], tb = t[b];
        if ((ta >= level) == (tb >= level)) {
            if (ta >= level) top = std::max(top, std::max(x[a].z(), x[b].z()));
            continue;
        }
        const double w = (level - ta) / (tb - ta);
        top = std::max(top, x[a].z() + w * (x[b].z() - x[a].z()));
    }
    return top;
}

HeatStage::HeatStage(const core::CaseFile& c, const core::Body& body) {
    thermal::Material m;
    m.density = c.real("material.density");
    m.conductivity = table(c, "material.conductivity");
    m.heat_capacity = table(c, "material.heat_capacity");
    network_ = std::make_unique<thermal::ThermalNetwork>(body, m, c.real("thermal.radius_ratio"));
    initial_ = c.real("thermal.initial_temperature") + kZeroCelsius;
    peak_ = initial_;
    cvode_.rtol = c.real("thermal.rtol");
    cvode_.max_steps = c.integer("thermal.max_steps");
    cvode_.atol = c.real("thermal.atol");
    explicit_ = c.string("thermal.solver") == "explicit";
    explicit_fraction_ = c.real("thermal.explicit_fraction");
    cvode_.linear_solver = c.string("thermal.linear_solver") == "klu"
                               ? thermal::LinearSolver::Klu
                               : thermal::LinearSolver::Spgmr;
    if (cvode_.linear_solver == thermal::LinearSolver::Klu && body.elements.size() > 20000)
        std::cerr << "abrade: warning: thermal.linear_solver = \"klu\" on " << body.elements.size()
                  << " elements: the direct factors fill in (measured 300x slower than spgmr on "
                     "the 41,671-element half sphere, docs/speed.md)\n";
    std::vector<Index> fixed; // the sets exist and are not empty: check_thermal_sets
    for (const std::string& name : c.strings("thermal.fixed_sets")) {
        const auto& idx = body.sets.get(name);
        fixed.insert(fixed.end(), idx.begin(), idx.end());
    }
    if (!fixed.empty()) network_->set_fixed(fixed);
}

void HeatStage::add_imposed_flux(const core::CaseFile& c, const core::Body& body) {
    thermal::FluxRegion region;
    region.part = c.string("thermal.flux_part");
    if (region.part.empty()) region.part = contact_part(body.shape);
    region.strip = c.string("thermal.flux_region") == "strip";
    region.half_length = c.real("thermal.flux_half_length");
    region.radius = c.real("thermal.flux_radius");
    thermal::HeatedRegion h =
        thermal::heated_region(body, *network_, region, c.real("thermal.flux"));
    if (h.elements.empty())
        c.fail(region.strip ? "thermal.flux_half_length" : "thermal.flux_radius",
               "no element lies in the heated region");
    heated_ = std::move(h.elements);
    heated_area_ = h.area;
    network_->add_source(std::move(h.source));
}

void HeatStage::add_convection(const core::CaseFile& c, const core::Body& body) {
    auto parts = c.strings("thermal.convective_parts");
    if (parts.empty()) parts = curved_parts(body.shape);
    network_->set_convection(c.real("thermal.convection_h"),
                             c.real("thermal.ambient_temperature") + kZeroCelsius,
                             thermal::exposed_area(body, parts, heated_));
}

void HeatStage::add_cut_sink(const core::Body& body) {
    std::vector<double> w = thermal::exposed_area(body, {"top"}, {});
    const auto names = body.shape.part_names();
    const double disc = body.shape.part_areas()[static_cast<size_t>(
        std::find(names.begin(), names.end(), "top") - names.begin())];
    const double a = std::sqrt(disc / kPi);
    for (double& x : w) // a_i / (pi a^2) of the disc's 4 a
        x *= 4.0 / (kPi * a);
    network_->add_source(
        thermal::CutSink{std::move(w), network_->material().conductivity, initial_});
}

void HeatStage::hold(const std::vector<Index>& set, double kelvin) {
    network_->set_fixed(set);
    held_.emplace_back(set, kelvin);
}

std::vector<double> HeatStage::start_temperatures() const {
    std::vector<double> t0(static_cast<size_t>(network_->size()), initial_);
    for (const auto& [set, kelvin] : held_)
        for (const Index i : set)
            t0[i] = kelvin;
    return t0;
}

double HeatStage::stored_at_start() const {
    return network_->enthalpy(start_temperatures().data(), initial_);
}

void HeatStage::start(std::span<const unsigned char> broken) {
    if (!broken.empty()) network_->set_broken(broken);
    make_solver(start_temperatures(), 0.0);
}

void HeatStage::make_solver(std::vector<double> start, double t0) {
    if (explicit_)
        solver_ = std::make_unique<thermal::ExplicitSolver>(*network_, std::move(start), t0,
                                                            explicit_fraction_);
    else
        solver_ = std::make_unique<thermal::CvodeSolver>(*network_, std::move(start), t0, cvode_);
}

void HeatStage::advance(double t) {
    // The heat's books are integrated by the solver with the temperatures.
    solver_->advance(t);
}

void HeatStage::set_contact_forces(const std::vector<double>& fn) {
    if (auto* s = network_->source<thermal::ContactFlux>()) s->update(fn);
}

void HeatStage::track_peaks(const std::vector<unsigned char>& third,
                            const std::vector<unsigned char>& fixed) {
    const std::vector<double>& t = temperatures();
    const double last = network_->material().conductivity.temperatures().back();
    for (size_t e = 0; e < t.size(); ++e) {
        if (mechanics::removed(fixed[e])) continue; // reported by the wear at its removal
        double& peak = third[e] ? peak_third_ : peak_grain_;
        peak = std::max(peak, t[e]);
        if (t[e] > last) past_tables_[e] = 1;
    }
}

double HeatStage::explicit_step() const {
    return explicit_ ? explicit_fraction_ * network_->explicit_limit(start_temperatures().data())
                     : 0.0;
}

bool HeatStage::friction_heating() const {
    return network_->source<thermal::FrictionHeating>() != nullptr;
}

void HeatStage::set_friction_work(const std::vector<double>& work, double t) {
    std::vector<unsigned char> conducts(work.size(), 0);
    for (Index e = 0; e < network_->size(); ++e)
        conducts[e] = work[e] > 0 && network_->connected(e) ? 1 : 0;
    thermal::FrictionHeating& f = *network_->source<thermal::FrictionHeating>();
    const double interval = t - solver_->time();
    if (!std::isfinite(interface_limit_) || !(interval > 0)) {
        f.update(work, interval, conducts);
        return;
    }
    // The interface cannot run hotter than the workpiece's melting point: each
    // touching element takes at most the power that brings it there by the interval's
    // end, to first order: C (T_lim - T) / dt less what reaches it otherwise now
    // (conduction, convection, other sources; the rate with no friction heat).
    const std::vector<double>& temp = temperatures();
    const auto n = static_cast<size_t>(network_->size());
    f.power.assign(n, 0.0);
    std::vector<double> rate(n), cap(n, 0.0);
    network_->rhs(temp.data(), rate.data());
    for (size_t e = 0; e < n; ++e)
        if (work[e] > 0) {
            const double c = network_->capacity(static_cast<Index>(e), temp[e]);
            cap[e] = c * ((interface_limit_ - temp[e]) / interval - rate[e]);
        }
    f.update(work, interval, conducts, &cap);
}

void HeatStage::set_contacts(const std::vector<thermal::ThermalNetwork::ContactPair>& pairs) {
    network_->set_contacts(pairs);
    conducting_max_ = std::max(conducting_max_, network_->contacts());
}

std::vector<core::SeriesColumn> HeatStage::columns(bool balance) {
    std::vector<core::SeriesColumn> c{
        {"peak_temperature", "K", "peak_temperature_C", 1.0, -kZeroCelsius},
        {"isotherm_200C_height", "m", "isotherm_200C_height_um", 1e6}};
    if (balance)
        c.insert(c.end(), {{"energy_in", "J", "energy_in_J"},
                           {"enthalpy", "J", "enthalpy_J"},
                           {"solver_steps", "-", "solver_steps"}});
    return c;
}

void HeatStage::add_row(std::vector<double>& row, const core::Body& body,
                        const std::vector<unsigned char>* broken, bool balance,
                        const std::vector<unsigned char>* fixed) {
    const auto& temp = temperatures();
    // Over the elements in the scene: a carried-off one keeps its removal temperature.
    double now = -kInf;
    for (size_t e = 0; e < temp.size(); ++e)
        if (!fixed || !mechanics::removed((*fixed)[e])) now = std::max(now, temp[e]);
    peak_ = std::max(peak_, now);
    row.push_back(now);
    row.push_back(isotherm_height(body, temp, 200.0 + kZeroCelsius, broken));
    if (balance)
        row.insert(row.end(), {energy_in(), network_->enthalpy(temp.data(), initial_),
                               static_cast<double>(solver_->stats().steps)});
}

void HeatStage::add_measures(nlohmann::json& m, const core::Body& body,
                             const std::vector<unsigned char>* broken) const {
    const auto& temp = temperatures();
    // With the peaks tracked every coupling interval (a scene with mechanics) the peak is
    // theirs: the outputs' readings alone miss what happens between two (the main job
    // with one output at its end read 1,866 C where its intervals read 2,072 C).
    const double peak = past_tables_.empty() ? peak_ : std::max({peak_, peak_grain_, peak_third_});
    m["peak_temperature_C"] = peak - kZeroCelsius;
    m["isotherm_200C_height_um"] = 1e6 * isotherm_height(body, temp, 200.0 + kZeroCelsius, broken);
    m["thermal_wall_s"] = wall_s_;
    m["thermal_solver"] = solver_name();
    m[solver_name()] = to_json(solver_->stats());
    // Energy balance of the heat: what came in against what is stored.
    const double stored = network_->enthalpy(temp.data(), initial_);
    const double in = energy_in();
    m["energy_in_J"] = in;
    m["enthalpy_J"] = stored;
    // What the sources brought in, less what held elements (thermal.fixed_sets,
    // temperature conditions) took, against what the others store since the start.
    double change = stored;
    if (network_->any_fixed()) {
        m["held_heat_J"] = held_in();
        change = stored - stored_at_start() + held_in();
    }
    m["energy_out_J"] = energy_out();
    // Relative to the largest of the flows: what the sources brought (the net in plus
    // what the sinks took: against the net alone a sink that takes most of the heat
    // would inflate the error), what the sinks took (a cooling body) and what the held
    // sets took (a run heated by its held sets alone).
    const double scale = std::max(
        {in + energy_out(), energy_out(), network_->any_fixed() ? std::abs(held_in()) : 0.0});
    m["thermal_energy_balance_error"] = scale != 0.0 ? std::abs(change - in) / scale : 0.0;
    if (contact_conduction) m["conducting_contacts_max"] = conducting_max_;
    if (!heated_.empty()) {
        m["heated_elements"] = heated_.size();
        m["heated_area_m2"] = heated_area_;
    }
    if (!past_tables_.empty()) {
        m["peak_grain_temperature_C"] = peak_grain_ - kZeroCelsius;
        m["peak_third_body_temperature_C"] =
            peak_third_ > 0 ? nlohmann::json(peak_third_ - kZeroCelsius) : nlohmann::json(nullptr);
        m["elements_past_property_tables"] =
            std::count(past_tables_.begin(), past_tables_.end(), 1);
    }
    if (const auto* s = network_->source<thermal::FrictionHeating>()) {
        m["friction_heat_J"] = s->heat;
        m["friction_heat_dropped_J"] = s->dropped;
        if (std::isfinite(interface_limit_)) m["friction_heat_to_workpiece_J"] = s->to_workpiece;
    }
    // What an explicit scheme would need: its stability limit at the start.
    const std::vector<double> t0(temp.size(), initial_);
    m["explicit_limit_s"] = network_->explicit_limit(t0.data());
}

void HeatStage::save(core::StateWriter& out) const {
    out.reals("temperature", temperatures());
    if (const auto* s = network_->source<thermal::ContactFlux>())
        out.reals("contact_flux_power", s->power);
    if (const auto* s = network_->source<thermal::FrictionHeating>()) {
        out.reals("friction_power", s->power);
        out.real("friction_heat", s->heat);
        out.real("friction_heat_dropped", s->dropped);
        if (std::isfinite(interface_limit_))
            out.real("friction_heat_to_workpiece", s->to_workpiece);
    }
    out.real("time", solver_->time());
    out.real("energy_in", energy_in());
    if (network_->any_fixed()) out.real("held_heat", held_in());
    out.real("energy_out", energy_out());
    out.real("peak", peak_);
    if (!past_tables_.empty()) {
        out.reals("peaks_grain_third", {peak_grain_, peak_third_});
        out.flags("past_tables", past_tables_);
    }
    out.count("conducting_contacts_max", conducting_max_);
    const thermal::SolverStats& s = solver_->stats();
    out.reals("solver_stats",
              {static_cast<double>(s.steps), static_cast<double>(s.rhs_evals),
               static_cast<double>(s.linear_iterations),
               static_cast<double>(s.preconditioner_setups),
               static_cast<double>(s.error_test_failures),
               static_cast<double>(s.nonlinear_failures), static_cast<double>(s.jtimes_evals)});
}

void HeatStage::restore(const core::StateReader& in) {
    std::vector<double> t = in.reals("temperature");
    if (t.size() != static_cast<size_t>(network_->size()))
        throw std::runtime_error("restart: the checkpoint's temperatures do not match this scene");
    if (auto* s = network_->source<thermal::ContactFlux>())
        s->power = in.reals("contact_flux_power");
    if (auto* s = network_->source<thermal::FrictionHeating>()) {
        s->power = in.reals("friction_power");
        s->heat = in.real("friction_heat");
        s->dropped = in.real("friction_heat_dropped");
        if (std::isfinite(interface_limit_))
            s->to_workpiece = in.real("friction_heat_to_workpiece");
    }
    // CVODE restarts its BDF history at every coupling boundary anyway, so a
    // checkpoint taken there restarts it identically from the temperatures.
    make_solver(std::move(t), in.real("time"));
    const std::vector<double> st = in.reals("solver_stats");
    auto n = [&](size_t i) { return i < st.size() ? static_cast<long>(st[i]) : 0L; };
    solver_->add_prior_stats({n(0), n(1), n(2), n(3), n(4), n(5), n(6)});
    solver_->add_prior_books({in.real("energy_in"),
                              network_->any_fixed() ? in.real("held_heat") : 0.0,
                              -in.real("energy_out")});
    peak_ = in.real("peak");
    if (!past_tables_.empty()) {
        const auto p = in.reals("peaks_grain_third");
        peak_grain_ = p[0];
        peak_third_ = p[1];
        past_tables_ = in.flags("past_tables");
    }
    conducting_max_ = static_cast<Index>(in.count("conducting_contacts_max"));
}

} // namespace abrade::coupling
