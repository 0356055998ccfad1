#include "coupling/wear_scene.hpp"

#include "core/errors.hpp"
#include "core/progress.hpp"
#include "coupling/thermal_scene.hpp"
#include "mechanics/integrator.hpp"
#include "mechanics/time_step.hpp"
#include "mechanics/wear_contacts.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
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
           e == "friction_heating";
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

nlohmann::json run_wear_scene(const core::CaseFile& c, core::Body& body,
                              const std::vector<std::string>& effects,
                              const std::filesystem::path& out, std::optional<viz::VtkSeries>& vtk,
                              bool quiet) {
    const auto t_start = std::chrono::steady_clock::now();
    const Index n = body.elements.size();
    // The body touches the workpiece at t = 0.
    double lowest = kInf;
    for (Index i = 0; i < n; ++i)
        lowest = std::min(lowest, body.elements.position[i].z() - body.elements.radius[i]);
    for (auto& p : body.elements.position)
        p.z() -= lowest;

    double volume = 0.0;
    for (Index i = 0; i < n; ++i)
        volume += body.elements.volume(i);
    const double rho_mu = c.real("micro.total_mass") / volume;
    ElementState s = ElementState::at_rest(body.elements, rho_mu);

    std::unique_ptr<CohesiveBeams> beams;
    const bool two_zone = has(effects, "two_zone");
    std::vector<unsigned char> bottom(static_cast<size_t>(n), 0);
    if (two_zone)
        for (const Index i : body.sets.get("bottom_zone"))
            bottom[i] = 1;
    if (has(effects, "beams")) {
        beams = std::make_unique<CohesiveBeams>(body.beams, body.elements,
                                                BeamSection{c.real("micro.radius_ratio"),
                                                            c.real("micro.youngs_modulus"),
                                                            c.real("micro.poisson")});
        const double strength = c.real("micro.failure_constant") * c.real("micro.failure_stress");
        for (Index k = 0; k < beams->size(); ++k) {
            // Two-zone: a beam is in the bottom zone when both its ends are.
            const bool hot = two_zone && bottom[beams->first()[k]] && bottom[beams->second()[k]];
            if (hot) beams->set_youngs_modulus(k, c.real("micro.youngs_modulus_hot"));
            const bool breakable = has(effects, "failure") && (!two_zone || hot);
            beams->set_strength(k, breakable ? strength : kInf);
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
    WearContacts contacts(body.elements.radius, cp, has(effects, "plane_contact"),
                          has(effects, "friction"), has(effects, "pair_contact"),
                          has(effects, "adhesion"));

    // Heat, when the scene asks for it: built on the shifted body.
    const bool heat = has(effects, "conduction");
    std::optional<ThermalScene> thermal;
    std::unique_ptr<thermal::CvodeSolver> cvode;
    if (heat) {
        thermal.emplace(build_thermal_scene(c, body, effects));
        if (beams) thermal->network->set_broken(beams->broken());
        cvode = std::make_unique<thermal::CvodeSolver>(
            *thermal->network, std::vector<double>(static_cast<size_t>(n), thermal->initial), 0.0,
            thermal->cvode);
    }
    const long interval = c.integer("coupling.interval");
    // Temperature to beam properties (MODEL.md section 4, continuous mode).
    const std::vector<double> e_table_t = [&] {
        std::vector<double> t;
        for (const double x : c.reals("material.temperatures"))
            t.push_back(x + kZeroCelsius);
        return t;
    }();
    std::optional<thermal::PropertyTable> e_macro, sigma_table;
    if (has(effects, "temperature_stiffness"))
        e_macro.emplace(e_table_t, c.reals("material.youngs_modulus"));
    if (has(effects, "temperature_strength")) {
        std::vector<double> t;
        for (const double x : c.reals("micro.failure_stress_temperatures"))
            t.push_back(x + kZeroCelsius);
        sigma_table.emplace(t, c.reals("micro.failure_stress_values"));
    }
    const double e_room = c.real("micro.youngs_modulus");
    const double constant_c = c.real("micro.failure_constant");
    auto update_beams = [&] {
        if (!beams || !cvode || (!e_macro && !sigma_table)) return;
        const auto& temp = cvode->temperatures();
        for (Index k = 0; k < beams->size(); ++k) {
            const double tk = 0.5 * (temp[beams->first()[k]] + temp[beams->second()[k]]);
            if (e_macro)
                beams->set_youngs_modulus(k,
                                          e_room * (*e_macro)(tk) / (*e_macro)(e_table_t.front()));
            if (sigma_table) {
                const double sf = (*sigma_table)(tk);
                beams->set_strength(k, std::isfinite(sf) ? constant_c * sf : kInf);
            }
        }
    };
    // Heat input of one coupling interval from the contacts at its start.
    const bool contact_flux = has(effects, "contact_flux");
    const bool friction_heat = has(effects, "friction_heating");
    std::vector<double> power(static_cast<size_t>(n), 0.0);
    auto heat_input = [&] {
        if (!contact_flux && !friction_heat) return;
        const auto& fn = contacts.plane_normal_force();
        const double q = c.real("thermal.contact_flux");
        const double share = (1.0 - c.real("thermal.heat_partition")) *
                             c.real("thermal.macro_friction") * c.real("workpiece.speed");
        for (Index i = 0; i < n; ++i) {
            power[i] = 0.0;
            if (fn[i] <= 0) continue;
            const double r = body.elements.radius[i];
            if (contact_flux) power[i] += q * kPi * r * r;
            if (friction_heat) power[i] += share * fn[i];
        }
        thermal->network->set_power(power);
    };

    // Load on the pressure surface, shared equally; those elements are held in x, y
    // and rotation (the rigid wheel).
    std::vector<Vec3> load(static_cast<size_t>(n), Vec3::Zero());
    double total_load = 0.0;
    if (has(effects, "load")) {
        const auto& ps = body.sets.get("pressure_surface");
        const double r_ps = c.real_if("load.pressure_radius").value_or(body.shape.top_radius());
        total_load = c.real("load.pressure") * kPi * r_ps * r_ps;
        for (const Index i : ps) {
            load[i] = Vec3(0, 0, -total_load / static_cast<double>(ps.size()));
            s.fixed[i] = FixX | FixY | FixRotation;
        }
    }

    const CriticalStep crit = critical_time_step(s, beams.get(), cp.stiffness);
    const double dt = c.real_if("run.dt").value_or(c.real("run.dt_factor") * crit.dt);
    if (dt > crit.dt)
        std::cerr << "abrade: warning: time step " << dt << " s is above the critical estimate "
                  << crit.dt << " s (element " << crit.element << ")\n";
    const IntegratorSettings settings{dt, 0.0};
    const double t_end = c.real("run.t_end");
    const auto n_steps = static_cast<long>(std::ceil(t_end / dt - 1e-9));
    const double dt_out = c.real("run.output_interval");

    std::vector<unsigned char> third(static_cast<size_t>(n), 0),
        had_beams(static_cast<size_t>(n), 0);
    std::vector<int> intact(static_cast<size_t>(n), 0);
    if (beams)
        for (Index k = 0; k < beams->size(); ++k) {
            ++intact[beams->first()[k]];
            ++intact[beams->second()[k]];
        }
    for (Index i = 0; i < n; ++i)
        had_beams[i] = intact[i] > 0;

    core::FieldRegistry fields;
    fields.publish({"velocity",
                    "m/s",
                    core::FieldLocation::Element,
                    3,
                    [&] { return std::span<const double>(s.v.data()->data(), 3 * s.v.size()); },
                    {}});
    if (cvode)
        fields.publish({"temperature",
                        "K",
                        core::FieldLocation::Element,
                        1,
                        [&] { return std::span<const double>(cvode->temperatures()); },
                        {}});
    fields.publish({"third_body", "-", core::FieldLocation::Element, 1, {}, [&] {
                        return std::span<const unsigned char>(third);
                    }});
    if (beams) {
        fields.publish({"von_mises",
                        "Pa",
                        core::FieldLocation::Beam,
                        1,
                        [&] { return std::span<const double>(beams->von_mises()); },
                        {}});
        fields.publish({"broken", "-", core::FieldLocation::Beam, 1, {}, [&] {
                            return std::span<const unsigned char>(beams->broken());
                        }});
        fields.publish({"break_time",
                        "s",
                        core::FieldLocation::Beam,
                        1,
                        [&] { return std::span<const double>(beams->break_time()); },
                        {}});
    }

    auto forces = [&] {
        for (Index i = 0; i < n; ++i) {
            s.f[i] = load[i];
            s.torque[i].setZero();
        }
        if (beams) beams->add_forces(s);
        contacts.add_forces(s, third, beams.get());
    };

    double wear_volume = 0.0, onset = -1.0, work = 0.0, max_height = 0.0, last_energy = kInf;
    Index third_count = 0, broken = 0;
    std::ofstream series(out / "series.csv");
    series << "time_s,wear_volume_mm3,wear_height_um,third_body_count,broken_beams,"
              "touching_elements,kinetic_energy_J"
           << (cvode ? ",peak_temperature_C,isotherm_200C_height_um" : "") << "\n";
    double peak = thermal ? thermal->initial : 0.0;
    series.precision(10);
    const bool sphere_based = body.shape.kind == core::ShapeKind::HalfSphere ||
                              body.shape.kind == core::ShapeKind::Cap ||
                              body.shape.kind == core::ShapeKind::Sphere;
    auto wear_height = [&] {
        return sphere_based ? cap_height_for_volume(body.shape.radius, wear_volume) : 0.0;
    };
    auto output = [&](double t) {
        series << t << "," << wear_volume * 1e9 << "," << 1e6 * wear_height() << "," << third_count
               << "," << broken << "," << contacts.touching() << "," << s.kinetic_energy();
        if (cvode) {
            const auto& temp = cvode->temperatures();
            const double now = *std::max_element(temp.begin(), temp.end());
            peak = std::max(peak, now);
            series << "," << now - kZeroCelsius << ","
                   << 1e6 * isotherm_height(body, temp, 200.0 + kZeroCelsius,
                                            beams ? &beams->broken() : nullptr);
        }
        series << "\n";
        if (vtk) vtk->write(t, body, fields, s.x);
    };
    forces();
    heat_input();
    update_beams();
    output(0.0);
    double thermal_s = 0.0;
    core::Progress progress("wear", quiet);
    long next_out = 1;
    const auto t_loop = std::chrono::steady_clock::now();
    for (long step = 1; step <= n_steps; ++step) {
        const double t = static_cast<double>(step) * dt;
        kick_drift(s, settings);
        forces();
        kick(s, settings);
        if (beams && has(effects, "failure")) {
            const std::vector<Index> now = beams->apply_failure(t);
            broken += static_cast<Index>(now.size());
            for (const Index k : now) {
                for (const Index e : {beams->first()[k], beams->second()[k]}) {
                    if (--intact[e] == 0 && had_beams[e] && !third[e]) {
                        third[e] = 1;
                        ++third_count;
                        wear_volume += body.elements.volume(e);
                        max_height = std::max(max_height, body.elements.position[e].z() +
                                                              body.elements.radius[e]);
                        s.fixed[e] = 0; // a torn-off element is free
                        if (onset < 0) onset = t;
                    }
                }
            }
        }
        // Staggered coupling: CVODE over the interval with the interval's heat input,
        // then the beams take the new temperatures.
        if (cvode && (step % interval == 0 || step == n_steps)) {
            const auto t0 = std::chrono::steady_clock::now();
            cvode->advance(t);
            heat_input();
            cvode->reinit(); // the sources jumped: restart the BDF history
            update_beams();
            thermal_s +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        // Guards: every step a cheap finiteness check of the kinetic energy; the
        // energy balance against the work of the load every 10 steps.
        double load_power = 0.0;
        for (Index i = 0; i < n; ++i)
            load_power += load[i].dot(s.v[i]);
        work += dt * std::abs(load_power);
        if (step % 10 == 0 || step == n_steps) {
            const double ke = s.kinetic_energy();
            Index worst = 0;
            for (Index i = 0; i < n; ++i) {
                if (!s.x[i].allFinite() || !s.v[i].allFinite()) {
                    std::ostringstream os;
                    os << "non-finite position or velocity of element " << i << " at t = " << t
                       << " s (step " << step << ")";
                    throw NumericalError(os.str());
                }
                if (s.mass[i] * s.v[i].squaredNorm() > s.mass[worst] * s.v[worst].squaredNorm())
                    worst = i;
            }
            const double strain = beams ? beams->strain_energy() : 0.0;
            // Friction and contacts can only feed so much: an explicit instability grows
            // without bound, far past what the load has done.
            const double bound = 100.0 * (work + total_load * 1e-6) + 1e-9;
            // An explicit instability grows geometrically: a thousandfold rise over ten
            // steps above a floor is not physics.
            const double floor = 1e-3 * total_load * body.report.mean_radius + 1e-15;
            const bool runaway = ke + strain > floor && ke + strain > 1e3 * last_energy;
            last_energy = ke + strain;
            if (!std::isfinite(ke) || ke + strain > bound || runaway) {
                std::ostringstream os;
                os << "unstable integration: mechanical energy " << ke + strain << " J ("
                   << (runaway ? "a thousandfold rise in ten steps" : "over 100x the work done")
                   << ", work of the load " << work << " J) at t = " << t << " s (step " << step
                   << ", dt " << dt << " s, critical estimate " << crit.dt
                   << " s); fastest element " << worst << " at (" << s.x[worst].transpose()
                   << ") m";
                throw NumericalError(os.str());
            }
        }
        if (t >= static_cast<double>(next_out) * dt_out - 0.5 * dt || step == n_steps) {
            output(t);
            ++next_out;
            progress.update(t / t_end, std::to_string(step) + " steps");
        }
    }
    progress.done();
    body.sets.set("third_body", [&] {
        std::vector<Index> v;
        for (Index i = 0; i < n; ++i)
            if (third[i]) v.push_back(i);
        return v;
    }());

    // Where beams broke: heights of broken beams (reference midpoints), and the cracks
    // inside the grain (broken beams whose two elements are both still grain).
    std::vector<double> heights;
    Index cracks = 0;
    if (beams)
        for (Index k = 0; k < beams->size(); ++k) {
            if (!beams->broken()[k]) continue;
            const Index a = beams->first()[k], b = beams->second()[k];
            heights.push_back(0.5 *
                              (body.elements.position[a].z() + body.elements.position[b].z()));
            if (!third[a] && !third[b]) ++cracks;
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
    if (cvode) {
        m["peak_temperature_C"] = peak - kZeroCelsius;
        m["isotherm_200C_height_um"] =
            1e6 * isotherm_height(body, cvode->temperatures(), 200.0 + kZeroCelsius,
                                  beams ? &beams->broken() : nullptr);
        m["thermal_wall_s"] = thermal_s;
        m["coupling_interval_steps"] = interval;
        const auto st = cvode->stats();
        m["cvode"] = to_json(st);
    }
    m["dt_s"] = dt;
    m["dt_critical_estimate_s"] = crit.dt;
    m["steps"] = n_steps;
    m["micro_density_kg_m3"] = rho_mu;
    m["load_N"] = total_load;
    m["wear_volume_mm3"] = wear_volume * 1e9;
    m["wear_height_um"] = 1e6 * wear_height();
    m["max_detached_height_um"] = 1e6 * max_height;
    m["wear_onset_ms"] = onset < 0 ? nlohmann::json(nullptr) : nlohmann::json(onset * 1e3);
    m["third_body_count"] = third_count;
    m["broken_beams"] = broken;
    m["contact_rebuilds"] = contacts.rebuilds();
    const double loop_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_loop).count();
    m["mechanics_wall_s"] = loop_s - thermal_s;
    m["element_steps_per_s"] =
        loop_s > thermal_s
            ? static_cast<double>(n) * static_cast<double>(n_steps) / (loop_s - thermal_s)
            : 0.0;
    m["wear_setup_wall_s"] = std::chrono::duration<double>(t_loop - t_start).count();
    return m;
}

} // namespace abrade::coupling
