#include "coupling/effect_registry.hpp"
#include "coupling/scene.hpp"
#include "coupling/workpieces.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace abrade::coupling {

Scene::Scene(const core::CaseFile& case_file, core::Body& b, std::vector<std::string> e)
    : c(case_file), body(b), effects(std::move(e)) {}

double Scene::time_of(long k) const {
    return mech ? static_cast<double>(k) * dt
                : std::min(static_cast<double>(k) * dt, c.real("run.t_end"));
}

std::string Scene::joined_effects() const {
    std::string out;
    for (const auto& e : effects)
        out += (out.empty() ? "" : ",") + e;
    return out;
}

std::vector<core::StateOwner*> Scene::owners() {
    std::vector<core::StateOwner*> out;
    if (mech) out = mech->owners();
    if (wear) out.push_back(&*wear);
    if (heat) out.push_back(&*heat);
    out.push_back(&output);
    return out;
}

namespace {

// The fields and series columns of the parts the scene has, nothing else.
void publish(Scene& s) {
    using core::FieldLocation;
    auto reals = [&](std::string name, std::string unit, FieldLocation where, int comp,
                     std::function<std::span<const double>()> get) {
        s.output.fields.publish(
            {std::move(name), std::move(unit), where, comp, std::move(get), {}});
    };
    auto flags = [&](std::string name, FieldLocation where,
                     std::function<std::span<const unsigned char>()> get) {
        s.output.fields.publish({std::move(name), "-", where, 1, {}, std::move(get)});
    };
    std::vector<core::SeriesColumn> cols{{"time", "s", "time_s"}};
    if (s.mech) {
        auto& st = s.mech->s;
        reals("velocity", "m/s", FieldLocation::Element, 3,
              [&st] { return std::span<const double>(st.v.data()->data(), 3 * st.v.size()); });
        // Eigen keeps a quaternion as (x, y, z, w).
        if (st.oriented())
            reals("orientation", "-", FieldLocation::Element, 4, [&st] {
                return std::span<const double>(st.q.data()->coeffs().data(), 4 * st.q.size());
            });
        reals("angular_velocity", "rad/s", FieldLocation::Element, 3,
              [&st] { return std::span<const double>(st.w.data()->data(), 3 * st.w.size()); });
    }
    if (s.heat) {
        auto& h = *s.heat;
        reals("temperature", "K", FieldLocation::Element, 1,
              [&h] { return std::span<const double>(h.temperatures()); });
    }
    if (s.wear) {
        auto& w = *s.wear;
        flags("third_body", FieldLocation::Element,
              [&w] { return std::span<const unsigned char>(w.third()); });
        const auto wear_cols = WearMeasures::columns();
        cols.insert(cols.end(), wear_cols.begin(), wear_cols.end());
        cols.insert(cols.end(), {{"touching_elements", "-", "touching_elements"},
                                 {"kinetic_energy", "J", "kinetic_energy_J"},
                                 {"escaped_elements", "-", "escaped_elements"}});
    }
    if (s.mech && s.mech->beams) {
        auto& b = *s.mech->beams;
        const auto beam = FieldLocation::Beam;
        reals("von_mises", "Pa", beam, 1, [&b] { return std::span<const double>(b.von_mises()); });
        reals("normal_stress", "Pa", beam, 1,
              [&b] { return std::span<const double>(b.normal_stress()); });
        reals("shear_stress", "Pa", beam, 1,
              [&b] { return std::span<const double>(b.shear_stress()); });
        flags("broken", beam, [&b] { return std::span<const unsigned char>(b.broken()); });
        reals("break_time", "s", beam, 1, [&b] { return std::span<const double>(b.break_time()); });
        // What a criterion other than von Mises compares with the strength, and the
        // element-stress criterion's tensors (xx, yy, zz, yz, xz, xy of each element's
        // neighbourhood): where a grain is about to fail, for ParaView.
        using mechanics::FailureCriterion;
        if (b.criterion() != FailureCriterion::VonMises)
            reals("equivalent_stress", "Pa", beam, 1,
                  [&b] { return std::span<const double>(b.equivalent_stress()); });
        if (b.criterion() == FailureCriterion::ElementStress)
            reals("element_stress", "Pa", FieldLocation::Element, 6, [&b] {
                const auto& t = b.neighbourhood_stress();
                return std::span<const double>(t.data()->data(), 6 * t.size());
            });
    }
    // A settled scene's contact patch (the paper's cases keep their series).
    if (s.mech && s.mech->settling)
        cols.insert(cols.end(), {{"contact_area", "m2", "contact_area_um2", 1e12},
                                 {"contact_radius", "m", "contact_radius_um", 1e6},
                                 {"grain_kinetic_to_elastic", "-", "grain_kinetic_to_elastic"},
                                 {"grain_internal_kinetic_to_elastic", "-",
                                  "grain_internal_kinetic_to_elastic"},
                                 {"workpiece_force", "N", "workpiece_force_N"}});
    if (s.mech && s.mech->settling && s.heat)
        cols.push_back(
            {"contact_layer_temperature", "K", "contact_layer_temperature_C", 1.0, -kZeroCelsius});
    if (s.mech && s.mech->descent)
        cols.push_back({"descent_velocity", "m/s", "descent_velocity_m_s"});
    // A case's own planes: each one's reaction (the paper's workpiece keeps its series).
    if (s.mech && s.mech->laws.plane && !s.c.names("plane").empty())
        for (const auto& w : s.workpieces)
            cols.push_back({w.name + ".normal_force", "N", w.name + ".normal_force_N"});
    if (s.heat) {
        const auto heat_cols = HeatStage::columns(!s.mech);
        cols.insert(cols.end(), heat_cols.begin(), heat_cols.end());
    }
    if (s.measures) {
        const auto set_cols = s.measures->columns();
        cols.insert(cols.end(), set_cols.begin(), set_cols.end());
    }
    s.output.series = core::SeriesTable(std::move(cols));
}

// A time step so short that the run cannot end in reasonable time (a stiffness with a
// typo: contact.stiffness 1e20 steps 4e-16 s, 1.2e11 steps for 0.05 ms) is said before
// it starts; the settling and the loop show their pace only once they run.
void step_count_warning(Scene& s) {
    double steps = static_cast<double>(s.n_steps);
    if (s.mech->settling) steps += s.mech->settling->max_time / s.dt;
    const double work = steps * static_cast<double>(s.body.elements.size());
    if (work <= 1e11) return;
    std::ostringstream os;
    os.precision(3);
    os << "the run takes up to " << steps << " steps of " << s.dt << " s"
       << (s.mech->settling ? " (settle.max_time included)" : "") << " on "
       << s.body.elements.size() << " elements, " << work
       << " element-steps (the main job's 2.8e8 take about 25 s on two cores): the "
          "stiffest contact or beam sets the step";
    s.warnings.push_back(os.str());
}

// The explicit heat solver steps at a fraction of the network's stability limit: a stiff
// network (a large convection_h, tiny elements) makes it take that many steps in each
// interval, where CVODE's implicit steps would not (a convection_h of 1e12 in the main job
// ran 0.02 ms for minutes without a word).
void explicit_cost_warning(Scene& s) {
    const double step = s.heat->explicit_step();
    const double span = s.mech ? static_cast<double>(s.interval) * s.dt : s.dt;
    if (step <= 0.0 || span <= 100.0 * step) return;
    std::ostringstream os;
    os.precision(3);
    os << "thermal.solver = \"explicit\": its stable step at the start is " << step
       << " s, so each heat interval of " << span << " s takes about "
       << static_cast<long>(std::ceil(span / step))
       << " steps (a stiff network: large thermal.convection_h or conductances, tiny "
          "elements); thermal.solver = \"cvode\" steps past the limit";
    s.warnings.push_back(os.str());
}

// With failure, a pair contact far stiffer than the beams: a compressed pair whose beam breaks
// hands its compression to the contact, whose elastic energy is then that many times the beam's,
// from nowhere (a cap at contact.stiffness 1e10 N/m, 3,000 times its beams, was stopped by the
// energy watch at any time step).
void stiffness_warning(Scene& s) {
    const MechanicsStage& m = *s.mech;
    if (!m.beams || m.beams->size() == 0 || !m.laws.pairs) return;
    std::vector<double> axial(static_cast<size_t>(m.beams->size()));
    for (Index k = 0; k < m.beams->size(); ++k)
        axial[static_cast<size_t>(k)] = m.beams->stiffness(k).axial;
    const auto mid = axial.begin() + static_cast<std::ptrdiff_t>(axial.size() / 2);
    std::nth_element(axial.begin(), mid, axial.end());
    if (m.contact.stiffness <= 10.0 * *mid) return;
    std::ostringstream os;
    os.precision(3);
    os << "contact.stiffness " << m.contact.stiffness << " N/m is " << m.contact.stiffness / *mid
       << " times the beams' median axial stiffness (" << *mid
       << " N/m): a compressed pair whose beam breaks gets that many times its elastic energy "
          "(the energy watch may stop the run)";
    s.warnings.push_back(os.str());
}

} // namespace

std::unique_ptr<Scene> build_scene(const core::CaseFile& c, core::Body& body,
                                   const std::vector<std::string>& effects) {
    const auto t_start = std::chrono::steady_clock::now();
    auto scene = std::make_unique<Scene>(c, body, effects);
    Scene& s = *scene;
    s.workpieces = workpieces(c);
    s.interval = c.integer("coupling.interval");
    if (any_mechanical(effects)) {
        // The body touches the workpiece at t = 0.
        double lowest = kInf;
        for (Index i = 0; i < body.elements.size(); ++i)
            lowest = std::min(lowest, body.elements.position[i].z() - body.elements.radius[i]);
        for (auto& p : body.elements.position)
            p.z() -= lowest;
        s.mech.emplace(c, body);
    }
    for (const Effect& e : effect_registry())
        if (e.build && std::binary_search(effects.begin(), effects.end(), e.name)) e.build(s);
    for (const std::string& name : c.names("condition"))
        find_effect(c.string("condition." + name + ".type"))->build_condition(s, name);
    // Only beams read an orientation: without them none is held or turned.
    if (s.mech && !s.mech->beams) s.mech->s.drop_orientations();
    if (s.mech && (c.real("damping.local") > 0 || c.real("damping.viscous") > 0)) {
        const std::string set = c.string("damping.set");
        if (!set.empty() && !body.sets.has(set))
            c.fail("damping.set", "this body has no set '" + set + "'");
        mechanics::Damping d{c.real("damping.local"), c.real("damping.viscous"), {}, {}};
        if (set.empty())
            for (Index i = 0; i < body.elements.size(); ++i)
                d.set.push_back(i);
        else
            d.set = body.sets.get(set);
        s.mech->damping = std::move(d);
    }
    if (s.mech && s.mech->settling) {
        double loads = s.mech->total_load;
        for (const auto& f : s.mech->set_forces)
            loads += f.largest();
        if (loads == 0)
            c.fail("effects.list", "settling ramps a load: the case has none (effect load or a "
                                   "force condition)");
    }
    if (s.mech) {
        s.mech->finish(c, body);
        s.wear.emplace(body, s.mech->beams.get());
        if (s.sweep) s.wear->enable_sweep();
        s.dt = s.mech->dt;
        s.n_steps = s.mech->n_steps;
    } else {
        // Without mechanics a step is an output interval, the last one cut at t_end.
        s.dt = c.real("run.output_interval");
        const double t_end = c.real("run.t_end");
        while ((static_cast<double>(s.n_steps) + 1) * s.dt < t_end + 0.5 * s.dt)
            ++s.n_steps;
    }
    if (s.heat) {
        static const std::vector<unsigned char> none;
        s.heat->start(s.broken() ? std::span<const unsigned char>(*s.broken())
                                 : std::span<const unsigned char>(none));
    }
    if (s.heat && s.mech) s.heat->enable_peak_tracking();
    if (s.mech && s.failure) stiffness_warning(s);
    if (s.mech && s.beam_temperature.expands())
        s.mech->watch->set_unbooked("the beams' thermal expansion");
    if (s.heat && s.mech && s.interval >= s.n_steps)
        s.warnings.push_back("coupling.interval (" + std::to_string(s.interval) +
                             " steps) is not shorter than the run (" + std::to_string(s.n_steps) +
                             " steps): the heat and the mechanics exchange only at its end");
    if (s.heat) explicit_cost_warning(s);
    if (s.mech) step_count_warning(s);
    if (const double dt_out = c.real("run.output_interval"); s.mech && dt_out < s.dt) {
        std::ostringstream os;
        os << "run.output_interval (" << dt_out << " s) is below the time step (" << s.dt
           << " s): an output every step, " << s.n_steps << " of them";
        s.warnings.push_back(os.str());
    }
    if (!c.names("measure").empty()) {
        s.measures.emplace(c, body, s.mech ? s.mech->beams.get() : nullptr);
        s.start_positions = body.elements.position;
    }
    publish(s);
    if (const std::string stop = c.string("run.stop_column"); !stop.empty()) {
        const auto& cols = s.output.series.columns();
        const auto column = [&cols](const std::string& name) {
            return std::find_if(cols.begin(), cols.end(), [&name](const core::SeriesColumn& k) {
                return k.csv_name == name;
            });
        };
        const auto it = column(stop);
        if (it == cols.end()) {
            std::string names;
            for (const auto& k : cols)
                names += (names.empty() ? "" : ", ") + k.csv_name;
            c.fail("run.stop_column", "series.csv has no column '" + stop + "'; it has " + names);
        }
        s.stop_column = it - cols.begin();
        s.broken_column = column("broken_beams") - cols.begin();
        s.stop_below_peak = c.real("run.stop_below_peak");
    }
    s.setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    return scene;
}

} // namespace abrade::coupling
