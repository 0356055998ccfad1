#include "coupling/effect_registry.hpp"

#include "coupling/effect_builders.hpp"
#include "coupling/scene.hpp"
#include "coupling/set_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace abrade::coupling {

namespace {

// The checks: keys an effect reads that can be refused before packing.
void check_two_zone(const core::CaseFile& c, const core::Shape&) {
    if (!c.has("sets.zone_height"))
        c.fail("effects.list", "effect 'two_zone' needs sets.zone_height (the height h_iso)");
}
void check_load(const core::CaseFile& c, const core::Shape& shape) {
    if (!std::isfinite(shape.top_height()))
        c.fail("effects.list", "effect 'load' needs a body with a flat top (pressure surface)");
}
void check_flux(const core::CaseFile& c, const core::Shape&) {
    if (c.real("thermal.flux") <= 0)
        c.fail(c.has("thermal.flux") ? "thermal.flux" : "effects.list",
               "effect 'flux' needs thermal.flux > 0");
}
void check_cut_sink(const core::CaseFile& c, const core::Shape& shape) {
    if (shape.kind != core::ShapeKind::Cap && shape.kind != core::ShapeKind::HalfSphere &&
        shape.kind != core::ShapeKind::Cylinder)
        c.fail("effects.list", "effect 'cut_sink' needs a body whose flat top is a disc (cap, "
                               "half_sphere or cylinder), not a " +
                                   core::to_string(shape.kind));
}
void check_temperature_stiffness(const core::CaseFile& c, const core::Shape&) {
    if (c.reals("material.youngs_modulus").size() != c.reals("material.temperatures").size())
        c.fail("material.youngs_modulus", "expected one value per material.temperatures entry");
}
void check_temperature_strength(const core::CaseFile& c, const core::Shape&) {
    const auto t = c.reals("micro.failure_stress_temperatures");
    const auto v = c.reals("micro.failure_stress_values");
    if (t.size() != v.size())
        c.fail("micro.failure_stress_values",
               "expected one value per micro.failure_stress_temperatures entry");
    for (size_t k = 1; k < t.size(); ++k)
        if (!(t[k] > t[k - 1]))
            c.fail("micro.failure_stress_temperatures", "temperatures must increase");
}

void check_ductile_transition(const core::CaseFile& c, const core::Shape&) {
    if (c.string("micro.failure_criterion") != "element_stress")
        c.fail("micro.failure_criterion", "effect 'ductile_transition' needs element_stress");
    const auto t = c.reals("micro.compressive_ratio_temperatures");
    if (c.reals("micro.compressive_ratio_values").size() != t.size())
        c.fail("micro.compressive_ratio_values",
               "expected one value per micro.compressive_ratio_temperatures entry");
    for (size_t k = 1; k < t.size(); ++k)
        if (!(t[k] > t[k - 1]))
            c.fail("micro.compressive_ratio_temperatures", "temperatures must increase");
}

void check_thermal_expansion(const core::CaseFile& c, const core::Shape&) {
    const auto t = c.reals("material.expansion_temperatures");
    if (c.reals("material.expansion_coefficients").size() != t.size())
        c.fail("material.expansion_coefficients",
               "expected one value per material.expansion_temperatures entry");
    for (size_t k = 1; k < t.size(); ++k)
        if (!(t[k] > t[k - 1]))
            c.fail("material.expansion_temperatures", "temperatures must increase");
}

const char* const kHeatNowhere = "heat has nowhere to go";
const char* const kTemperatures = "it needs the elements' temperatures";

std::vector<Effect> make_registry() {
    std::vector<Effect> r;
    auto add = [&r](Effect e) { r.push_back(std::move(e)); };
    // Mechanics, in build order: beams before what sets their properties.
    add({"beams",
         "cohesive Euler-Bernoulli beams between the packed elements (Andre et al.)",
         "mechanics",
         {},
         {},
         {"micro.radius_ratio", "micro.youngs_modulus", "micro.poisson"},
         "broken flags, break times, E_mu and strength per beam",
         true,
         build_beams});
    add({"two_zone",
         "the paper's zones: bottom-zone beams take the hot E_mu and alone may break",
         "coupling",
         {{"beams", "zones set beam properties"}},
         {},
         {"sets.zone_height", "micro.youngs_modulus_hot"},
         "",
         true,
         build_two_zone,
         check_two_zone});
    add({"failure",
         "beams break when sigma_vm > C sigma_f_mu (or by Coulomb-Mohr on the beam or on "
         "the elements' stress: micro.failure_criterion), those of micro.failure_set if "
         "given; elements left without beams become third body",
         "mechanics",
         {{"beams", "only beams break"}},
         {},
         {"micro.failure_stress", "micro.failure_constant", "micro.failure_criterion",
          "micro.compressive_ratio", "micro.stress_rings", "micro.failure_set"},
         "third-body flags, intact beams per element, the wear measures",
         true,
         build_failure});
    add({"plane_contact",
         "elements against the workpiece planes: z = 0, or the case's [plane.NAME] "
         "(spring-dashpot)",
         "mechanics",
         {},
         {},
         {"contact.stiffness", "contact.restitution", "plane.*.point", "plane.*.normal"},
         "",
         true,
         build_plane_contact});
    add({"friction",
         "Tangential Friction: F_t = mu F_n along the workpiece's sliding direction (mu: "
         "contact.friction or the plane's friction)",
         "mechanics",
         {{"plane_contact", "friction acts on elements touching the workpiece"}},
         {},
         {"contact.friction", "contact.friction_third_body", "workpiece.sliding_direction",
          "plane.*.sliding_direction", "plane.*.friction"},
         "",
         true,
         build_friction});
    add({"pair_contact",
         "contacts between elements no intact beam joins (neighbour list)",
         "mechanics",
         {},
         {},
         {"contact.stiffness", "contact.restitution", "contact.friction_third_body"},
         "the neighbour list's reference positions",
         true,
         build_pair_contact});
    add({"adhesion",
         "third body held by adhesion: F_a = gamma kappa R_eff within a range",
         "mechanics",
         {{"pair_contact", "adhesion acts between elements in contact"}},
         {},
         {"contact.adhesion", "contact.adhesion_workpiece", "contact.adhesion_range"},
         "",
         true,
         build_adhesion});
    add({"pair_friction",
         "pair contacts with a tangential spring with history, a Coulomb limit and torques "
         "(the law of LAMMPS gran/hooke/history); replaces their kinetic friction",
         "mechanics",
         {{"pair_contact", "friction acts between elements in contact"}},
         {},
         {"contact.friction_grain", "contact.friction_third_body",
          "contact.tangential_stiffness_ratio"},
         "each touching pair's spring stretch",
         true,
         build_pair_friction});
    add({"load",
         "total force p_r pi R_ps^2 on the pressure surface (shared equally or as Boussinesq's "
         "traction), held in x, y and rotation",
         "mechanics",
         {},
         {},
         {"load.pressure", "load.pressure_radius", "load.share"},
         "",
         true,
         build_load,
         check_load});
    add({"servo_descent",
         "the loaded grain's mean motion along the load without inertia: a servo sets it "
         "from the grain's force balance each step (the wheel's hold; mass scaling then "
         "scales only the deformation)",
         "mechanics",
         {{"load", "the servo holds the loaded grain"}},
         {},
         {"load.descent_speed", "load.descent_time"},
         "the fastest descent",
         true,
         build_servo_descent});
    add({"settling",
         "the load comes on in a damped ramp, without friction, heat or failure, until the "
         "workpiece carries it; t = 0 of the contact starts from rest after",
         "coupling",
         {{"plane_contact", "the workpiece carries the settled load"}},
         {},
         {"settle.ramp_time", "settle.damping", "settle.tolerance", "settle.share",
          "settle.max_time", "settle.failure", "settle.check_interval"},
         "how it settled (steps, time, share, residual)",
         true,
         build_settling});
    // Heat: the network before its sources; the imposed flux before convection, which
    // leaves the heated elements out.
    add({"conduction",
         "heat conduction through the beams, integrated by CVODE (or explicitly)",
         "thermal",
         {},
         {},
         {"material.*", "thermal.radius_ratio", "thermal.initial_temperature", "thermal.fixed_sets",
          "thermal.solver", "thermal.explicit_fraction", "thermal.linear_solver", "thermal.rtol",
          "thermal.atol", "thermal.max_steps", "coupling.interval"},
         "temperatures, solver statistics, heat in so far",
         false,
         build_conduction});
    add({"flux",
         "an imposed flux density over a strip or a patch of a boundary part",
         "thermal",
         {{"conduction", kHeatNowhere}},
         {},
         {"thermal.flux", "thermal.flux_region", "thermal.flux_half_length", "thermal.flux_radius",
          "thermal.flux_part"},
         "",
         false,
         build_flux,
         check_flux});
    add({"convection",
         "convection h (T_amb - T) from the convective parts",
         "thermal",
         {{"conduction", kHeatNowhere}},
         {},
         {"thermal.convection_h", "thermal.ambient_temperature", "thermal.convective_parts"},
         "",
         false,
         build_convection});
    add({"cut_sink",
         "the rest of the body beyond its flat top, a half-space at the initial temperature: "
         "the top's disc conducts 4 a (Phi(T) - Phi(T_0)) into it (Phi the antiderivative of "
         "K), each element its area's share",
         "thermal",
         {{"conduction", kHeatNowhere}},
         {},
         {"thermal.initial_temperature"},
         "",
         false,
         build_cut_sink,
         check_cut_sink});
    add({"contact_flux",
         "a flux density over each element touching the workpiece (pi R^2)",
         "thermal",
         {{"plane_contact", "heat enters where elements touch the workpiece"},
          {"conduction", kHeatNowhere}},
         {},
         {"thermal.contact_flux"},
         "each element's power of the interval",
         true,
         build_contact_flux});
    add({"friction_heating",
         "(1 - R_w) times the work of the applied friction (mu F_n s) into the elements it "
         "acted on, every coupling interval, conserved",
         "thermal",
         {{"friction", "the heat is the work of the applied friction"},
          {"conduction", kHeatNowhere}},
         {},
         {"thermal.heat_partition", "contact.friction", "workpiece.speed", "plane.*.speed"},
         "each element's power of the interval",
         true,
         build_friction_heating});
    add({"interface_limit",
         "the grain-workpiece interface runs no hotter than the workpiece's melting point: "
         "friction heat that would take a touching element past workpiece.melting_temperature "
         "goes into the workpiece instead (counted)",
         "coupling",
         {{"friction_heating", "it bounds the friction's heat"}},
         {},
         {"workpiece.melting_temperature"},
         "the heat passed to the workpiece",
         false,
         build_interface_limit});
    add({"melting",
         "at each coupling boundary, a grain element past material.melting_temperature "
         "leaves the body as third body (its beams break), and a third-body element past it "
         "is carried off by the workpiece as a molten film: removed from the scene (no "
         "contact, no motion), its volume still worn",
         "coupling",
         {{"beams", "an element leaves the body by its beams"},
          {"conduction", "melting follows the temperatures"}},
         {},
         {"material.melting_temperature"},
         "the counts of melted and carried-off elements",
         true,
         build_melting});
    add({"debris_removal",
         "at each coupling boundary, a third-body element the sliding workpiece rubs "
         "(friction power > 0) leaves with it: removed from the scene (no contact, no "
         "motion, no more heat), its volume still worn; without it the third body stays in "
         "the contact, held by adhesion, as in the paper",
         "coupling",
         {{"failure", "only third body is swept"},
          {"friction", "it sweeps what the sliding workpiece rubs"}},
         {},
         {},
         "the count of swept elements",
         true,
         build_debris_removal});
    add({"contact_conduction",
         "heat through element contacts no intact beam joins, G = 2 K a, a = sqrt(R_eff overlap) "
         "or the real (Hertz) contact's radius",
         "thermal",
         {{"pair_contact", "it conducts through the element contacts"},
          {"conduction", "it is a path of heat conduction"}},
         {},
         {"contact.conduction_radius"},
         "",
         true,
         build_contact_conduction});
    // Coupling: temperature to beam properties.
    add({"temperature_stiffness",
         "E_mu of each beam follows E(T) at its ends' mean temperature",
         "coupling",
         {{"beams", "it sets the beams' E_mu"}, {"conduction", kTemperatures}},
         {{"two_zone", "both set the beams' properties: choose one mode"}},
         {"material.youngs_modulus", "micro.youngs_modulus"},
         "",
         true,
         build_temperature_stiffness,
         check_temperature_stiffness});
    add({"temperature_strength",
         "each beam's strength follows the sigma_f table (times C)",
         "coupling",
         {{"failure", "it sets the beams' strength"}, {"conduction", kTemperatures}},
         {{"two_zone", "both set the beams' properties: choose one mode"}},
         {"micro.failure_stress_temperatures", "micro.failure_stress_values",
          "micro.failure_constant"},
         "",
         true,
         build_temperature_strength,
         check_temperature_strength});
    add({"ductile_transition",
         "the element-stress criterion's m follows each beam's temperature: brittle "
         "(compression far stronger than tension) where cold, ductile (alike) where hot",
         "coupling",
         {{"failure", "it sets the failure criterion's ratio"}, {"conduction", kTemperatures}},
         {{"two_zone", "both set the beams' properties: choose one mode"}},
         {"micro.compressive_ratio_temperatures", "micro.compressive_ratio_values"},
         "",
         true,
         build_ductile_transition,
         check_ductile_transition});
    add({"thermal_expansion",
         "each beam's free length follows the thermal strain of its ends (secant "
         "alpha(T) from material.expansion_reference); elements keep their size",
         "coupling",
         {{"beams", "it sets the beams' rest length"}, {"conduction", kTemperatures}},
         {{"two_zone", "the two-zone mode has no temperatures"}},
         {"material.expansion_temperatures", "material.expansion_coefficients",
          "material.expansion_reference"},
         "the beams' rest lengths",
         true,
         build_thermal_expansion,
         check_thermal_expansion});
    // Conditions on a set ([condition.NAME], type = the name).
    auto condition = [&add](std::string name, std::string doc, std::string room,
                            std::vector<EffectLink> needs, std::vector<std::string> keys,
                            bool mechanical, void (*build)(Scene&, const std::string&),
                            void (*check)(const core::CaseFile&, const std::string&),
                            std::string holds) {
        Effect e{std::move(name),
                 std::move(doc),
                 std::move(room),
                 std::move(needs),
                 {},
                 std::move(keys),
                 "",
                 mechanical};
        e.build_condition = build;
        e.check_condition = check;
        e.holds = std::move(holds);
        add(std::move(e));
    };
    const char* const kSetHeat = "a set's heat needs the temperatures";
    condition("fix", "condition: the set's translations (axes) and rotation held", "mechanics", {},
              {"condition.*.axes", "condition.*.rotation"}, true, build_fix, check_fix, "motion");
    condition("velocity",
              "condition: the set moves at a prescribed velocity (times a ramp) along its "
              "axes (all three by default)",
              "mechanics", {},
              {"condition.*.velocity", "condition.*.axes", "condition.*.ramp_times",
               "condition.*.ramp_factors"},
              true, build_velocity, check_velocity, "motion");
    condition("force",
              "condition: a total force on the set (times a ramp), shared equally or by "
              "area",
              "mechanics", {},
              {"condition.*.force", "condition.*.share", "condition.*.ramp_times",
               "condition.*.ramp_factors"},
              true, build_force, check_force, "");
    condition("temperature", "condition: the set held at a temperature from the start", "thermal",
              {{"conduction", kSetHeat}}, {"condition.*.temperature"}, false,
              build_held_temperature, check_held_temperature, "temperature");
    condition("heat_flux", "condition: a flux density over the area the set stands for", "thermal",
              {{"conduction", kSetHeat}},
              {"condition.*.flux", "condition.*.area", "condition.*.share"}, false, build_heat_flux,
              check_heat_flux, "heat");
    condition("set_convection", "condition: convection h (T_amb - T) over the set's area",
              "thermal", {{"conduction", kSetHeat}},
              {"condition.*.h", "condition.*.ambient", "condition.*.area", "condition.*.share"},
              false, build_set_convection, check_set_convection, "heat");
    return r;
}

std::string names_of_all() {
    std::vector<std::string> names;
    for (const Effect& e : effect_registry())
        names.push_back(e.name);
    std::sort(names.begin(), names.end());
    std::string list;
    for (const auto& n : names)
        list += (list.empty() ? "" : ", ") + n;
    return list;
}

} // namespace

const std::vector<Effect>& effect_registry() {
    static const std::vector<Effect> r = make_registry();
    return r;
}

const Effect* find_effect(const std::string& name) {
    for (const Effect& e : effect_registry())
        if (e.name == name) return &e;
    return nullptr;
}

bool any_mechanical(const std::vector<std::string>& effects) {
    return std::any_of(effects.begin(), effects.end(), [](const std::string& n) {
        const Effect* e = find_effect(n);
        return e && e->mechanical;
    });
}

std::vector<std::string> checked_effects(const core::CaseFile& c) {
    std::vector<std::string> effects = c.strings("effects.list");
    for (const auto& name : effects)
        if (!find_effect(name))
            c.fail("effects.list",
                   "unknown value \"" + name + "\"; expected one of: " + names_of_all());
    for (const auto& name : effects)
        if (find_effect(name)->build_condition)
            c.fail("effects.list", "'" + name +
                                       "' is a condition: write it as a [condition.NAME] "
                                       "table with type = \"" +
                                       name + "\" and its set");
    std::sort(effects.begin(), effects.end());
    if (std::adjacent_find(effects.begin(), effects.end()) != effects.end())
        c.fail("effects.list", "an effect is listed twice");
    // The conditions: their types join the effects (once each).
    std::map<std::string, std::vector<std::pair<std::string, const Effect*>>> on_set;
    for (const std::string& name : c.names("condition")) {
        const std::string k = "condition." + name + ".";
        require(c, name, "type", "what it does");
        require(c, name, "set", "the set it acts on");
        const Effect* e = find_effect(c.string(k + "type"));
        if (!e || !e->build_condition) {
            std::string list;
            for (const Effect& x : effect_registry())
                if (x.build_condition) list += (list.empty() ? "" : ", ") + x.name;
            c.fail(k + "type",
                   "unknown value \"" + c.string(k + "type") + "\"; expected one of: " + list);
        }
        const std::string set = c.string(k + "set"); // a known one: core::check_case_sets
        for (const auto& [other, o] : on_set[set]) {
            const bool motion = e->holds == "motion" && o->holds == "motion";
            const bool heat =
                (e->holds == "temperature" && !o->holds.empty() && o->holds != "motion") ||
                (o->holds == "temperature" && !e->holds.empty() && e->holds != "motion");
            if (motion || heat)
                c.fail(k + "set", "conditions '" + other + "' (" + o->name + ") and '" + name +
                                      "' (" + e->name + ") conflict on set '" + set + "'");
        }
        on_set[set].emplace_back(name, e);
        e->check_condition(c, name);
        if (!listed(effects, e->name)) effects.push_back(e->name);
    }
    std::sort(effects.begin(), effects.end());
    for (const Effect& e : effect_registry()) {
        if (!listed(effects, e.name)) continue;
        for (const EffectLink& n : e.needs)
            if (!listed(effects, n.effect))
                c.fail("effects.list",
                       "effect '" + e.name + "' needs effect '" + n.effect + "' (" + n.why + ")");
        for (const EffectLink& x : e.excludes)
            if (listed(effects, x.effect))
                c.fail("effects.list", "effect '" + x.effect + "' and effect '" + e.name +
                                           "' exclude each other (" + x.why + ")");
    }
    return effects;
}

void check_effect_keys(const core::CaseFile& c, const core::Shape& shape,
                       const std::vector<std::string>& effects) {
    if (!effects.empty() && c.real("run.t_end") <= 0)
        c.fail(c.has("run.t_end") ? "run.t_end" : "effects.list",
               "a scene with effects needs run.t_end > 0");
    for (const Effect& e : effect_registry())
        if (e.check && listed(effects, e.name)) e.check(c, shape);
}

bool listed(const std::vector<std::string>& effects, const std::string& e) {
    return std::find(effects.begin(), effects.end(), e) != effects.end();
}

} // namespace abrade::coupling
