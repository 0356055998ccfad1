// `abrade calibrate`: the beams' r_mu and E_mu fitted to a macro E and nu by tensile
// tests, the thermal radius ratio fitted to a macro conductivity by a conduction
// bar, or the beams' strength fitted to a macro strength by a test to failure. The tests are either
// built in (the virtual tensile test on the case's body) or the case itself, run once per trial
// like `abrade run` (calibration.test), so what calibrates is a scene a user can read, run and
// change.
#include "core/errors.hpp"
#include "core/progress.hpp"
#include "coupling/effect_registry.hpp"
#include "coupling/run_prepare.hpp"
#include "mechanics/tensile_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

namespace abrade::coupling {

namespace fs = std::filesystem;

namespace {

std::string exact(double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

// A --set override of a list of reals: "key=[a,b,...]", exactly.
std::string list_override(const std::string& key, const std::vector<double>& values) {
    std::string out = key + "=[";
    for (size_t k = 0; k < values.size(); ++k) {
        if (k > 0) out += ',';
        out += exact(values[k]);
    }
    return out + "]";
}

double section_area(const core::Shape& shape) {
    return shape.kind == core::ShapeKind::Box ? shape.size.x() * shape.size.y()
                                              : kPi * shape.radius * shape.radius;
}

// The measure calibration.KEY names must exist and measure `quantity`.
std::string measure(const core::CaseFile& c, const char* key, const char* quantity) {
    const std::string k = std::string("calibration.") + key;
    const std::string name = c.string(k);
    const auto names = c.names("measure");
    if (std::find(names.begin(), names.end(), name) == names.end())
        c.fail(k, "the case has no [measure." + name + "]");
    const auto q = c.strings("measure." + name + ".quantities");
    if (std::find(q.begin(), q.end(), quantity) == q.end())
        c.fail(k, "measure '" + name + "' does not measure " + quantity);
    return name;
}

} // namespace

void check_calibration_keys(const core::CaseFile& c) {
    const std::string test = c.string("calibration.test");
    if (test == "tensile") {
        (void)measure(c, "platen", "force");
        (void)measure(c, "gauge", "strain");
    } else if (test == "conduction") {
        (void)measure(c, "flow", "heat_flow");
        (void)measure(c, "gradient", "temperature_gradient");
    } else if (test == "strength") {
        (void)measure(c, "platen", "force");
        if (!c.has("calibration.stress_per_newton"))
            c.fail("calibration.test", "strength: needs calibration.stress_per_newton");
        const auto t = c.reals("calibration.strength_temperatures");
        if (t.size() != c.reals("calibration.strength_values").size() || t.empty())
            c.fail("calibration.strength_values",
                   "expected one strength per calibration.strength_temperatures");
        for (size_t k = 1; k < t.size(); ++k)
            if (!(t[k] > t[k - 1]))
                c.fail("calibration.strength_temperatures", "temperatures must increase");
        for (const double seed : c.reals("calibration.seeds"))
            if (seed != std::floor(seed)) c.fail("calibration.seeds", "a seed is a whole number");
    }
}

namespace {

// One run of the case with these overrides; its summary's final measures.
nlohmann::json trial(const RunOptions& base, const fs::path& dir,
                     const std::vector<std::string>& overrides) {
    RunOptions r = base;
    r.overrides.insert(r.overrides.end(), overrides.begin(), overrides.end());
    r.output_dir = dir;
    r.quiet = true;
    const fs::path out = run_case(r).dir;
    const auto s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
    return s.value("measures_final", nlohmann::json::object());
}

double final_value(const nlohmann::json& f, const std::string& column) {
    if (!f.contains(column))
        throw std::runtime_error("the run's summary.json has no final " + column);
    return f[column].get<double>();
}

nlohmann::json calibrate_beams(const RunOptions& options, const Prepared& prep,
                               core::Progress& tests) {
    const core::CaseFile& c = prep.c;
    const double e = c.real("calibration.youngs_modulus"), nu = c.real("calibration.poisson");
    const mechanics::BeamSection start{c.real("micro.radius_ratio"), c.real("micro.youngs_modulus"),
                                       c.real("micro.poisson")};
    auto note = [&](int n, const mechanics::BeamSection& s, const mechanics::TensileResult& r) {
        std::ostringstream os;
        os.precision(4);
        os << "tensile test " << n << ": r_mu " << s.radius_ratio << ", E_mu "
           << s.youngs_modulus / 1e9 << " GPa -> E " << r.youngs_modulus / 1e9 << " GPa, nu "
           << r.poisson << " (targets " << e / 1e9 << " GPa, " << nu << ")";
        tests.note(os.str());
    };
    mechanics::Calibration cal;
    nlohmann::json j;
    if (c.string("calibration.test").empty()) {
        // The built-in test on the case's body.
        core::Body body = core::pack(prep.packing);
        core::bond_floaters(body, prep.packing.min_beams);
        j["n_elements"] = body.elements.size();
        cal = mechanics::calibrate(body, e, nu, start, c.real("calibration.tolerance"), note);
    } else {
        const std::string platen = measure(c, "platen", "force");
        const std::string gauge = measure(c, "gauge", "strain");
        const double area = section_area(prep.packing.shape);
        int n = 0;
        const mechanics::TensileTest run = [&](const mechanics::BeamSection& s) {
            const auto f = trial(options, prep.out / ("test_" + std::to_string(++n)),
                                 {"micro.radius_ratio=" + exact(s.radius_ratio),
                                  "micro.youngs_modulus=" + exact(s.youngs_modulus),
                                  "micro.poisson=" + exact(s.poisson)});
            mechanics::TensileResult r;
            r.axial_strain = final_value(f, gauge + ".strain_zz");
            r.stress = -final_value(f, platen + ".force_z_sum") / area;
            r.youngs_modulus = r.stress / r.axial_strain;
            r.poisson =
                -0.5 *
                (final_value(f, gauge + ".strain_xx") + final_value(f, gauge + ".strain_yy")) /
                r.axial_strain;
            return r;
        };
        cal = mechanics::calibrate(run, e, nu, start, c.real("calibration.tolerance"), note);
    }
    std::ostringstream done;
    done << "(" << cal.tensile_tests << " tensile tests)";
    tests.done(done.str());
    j["target_youngs_modulus_Pa"] = e;
    j["target_poisson"] = nu;
    j["radius_ratio"] = cal.section.radius_ratio;
    j["youngs_modulus_Pa"] = cal.section.youngs_modulus;
    j["micro_poisson"] = cal.section.poisson;
    j["reached_youngs_modulus_Pa"] = cal.check.youngs_modulus;
    j["reached_poisson"] = cal.check.poisson;
    j["tensile_tests"] = cal.tensile_tests;
    return j;
}

// The network is linear in A_th ~ r_th^2: one run gives the ratio, a second checks it.
nlohmann::json calibrate_conduction(const RunOptions& options, const Prepared& prep,
                                    core::Progress& tests) {
    const core::CaseFile& c = prep.c;
    const std::string flow = measure(c, "flow", "heat_flow");
    const std::string gradient = measure(c, "gradient", "temperature_gradient");
    const double area = section_area(prep.packing.shape);
    const double target = c.real("calibration.conductivity");
    int n = 0;
    auto conductivity = [&](double ratio) {
        const auto f = trial(options, prep.out / ("test_" + std::to_string(++n)),
                             {"thermal.radius_ratio=" + exact(ratio)});
        const double k = final_value(f, flow + ".heat_flow") /
                         (area * -final_value(f, gradient + ".temperature_gradient_z"));
        std::ostringstream os;
        os.precision(5);
        os << "conduction test " << n << ": r_th " << ratio << " -> K " << k << " W/mK (target "
           << target << ")";
        tests.note(os.str());
        return k;
    };
    const double r0 = c.real("thermal.radius_ratio");
    const double k0 = conductivity(r0);
    const double ratio = r0 * std::sqrt(target / k0);
    const double check = conductivity(ratio);
    tests.done("(2 conduction tests)");
    return {{"target_conductivity_W_mK", target}, {"trial_radius_ratio", r0},
            {"trial_conductivity_W_mK", k0},      {"thermal_radius_ratio", ratio},
            {"reached_conductivity_W_mK", check}, {"conduction_tests", 2}};
}

// A brittle test's strength is linear in the beams' strength: with every
// prescribed velocity scaled with it, the whole motion up to the first break scales
// (forces, displacements, velocities; local damping is of degree one), and the
// breaks come at the same times. So each round scales micro.failure_stress by
// target / reached over the mean of the packings, and the micro table is the macro
// table times the ratio found at its first temperature; a run heated uniformly to
// the table's last temperature checks it there.
nlohmann::json calibrate_strength(const RunOptions& options, const Prepared& prep,
                                  core::Progress& tests) {
    const core::CaseFile& c = prep.c;
    // (`abrade run` may run the case without failure, for its elastic part.)
    if (!listed(prep.effects, "failure"))
        c.fail("effects.list", "calibration.test = \"strength\" breaks its sample: the case "
                               "lists no effect failure");
    const std::string platen = measure(c, "platen", "force");
    const std::string column = platen + ".force_z_sum";
    const std::vector<double> temps = c.reals("calibration.strength_temperatures");
    const std::vector<double> values = c.reals("calibration.strength_values");
    const double per_newton = c.real("calibration.stress_per_newton");
    const double tolerance = c.real("calibration.tolerance");
    std::vector<long> seeds;
    for (const double v : c.reals("calibration.seeds"))
        seeds.push_back(static_cast<long>(v));
    if (seeds.empty()) seeds.push_back(c.integer("body.seed"));
    const double micro0 = c.real("micro.failure_stress");
    int n = 0;
    // Every prescribed velocity scaled by `factor`: a trial breaks when the case does.
    auto velocities = [&](double factor) {
        std::vector<std::string> out;
        for (const auto& name : c.names("condition")) {
            if (c.string("condition." + name + ".type") != "velocity") continue;
            const std::string key = "condition." + name + ".velocity";
            std::vector<double> v = c.reals(key);
            for (double& x : v)
                x *= factor;
            out.push_back(list_override(key, v));
        }
        return out;
    };
    // The peak of |force_z| over the run times per_newton, per packing; the sample
    // must have broken: its force fallen under run.stop_below_peak of that peak.
    auto strengths = [&](double factor, const std::vector<std::string>& extra) {
        std::vector<double> out;
        for (const long seed : seeds) {
            RunOptions r = options;
            for (const auto& v : velocities(factor))
                r.overrides.push_back(v);
            r.overrides.insert(r.overrides.end(), extra.begin(), extra.end());
            r.overrides.push_back("body.seed=" + std::to_string(seed));
            // A trial ends once its sample has broken, unless the case watches its own.
            if (c.string("run.stop_column").empty())
                r.overrides.push_back("run.stop_column=\"" + column + "\"");
            r.output_dir = prep.out / ("test_" + std::to_string(++n));
            r.quiet = true;
            const fs::path dir = run_case(r).dir;
            const auto j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
            auto get = [&](const char* which) {
                return final_value(j.value(which, nlohmann::json::object()), column);
            };
            const double peak = std::max(-get("measures_min"), get("measures_max"));
            const double last = std::abs(get("measures_final"));
            if (!(last < c.real("run.stop_below_peak") * peak))
                c.fail("run.t_end", "strength test " + std::to_string(n) +
                                        ": the sample still carries " +
                                        std::to_string(last / peak * 100.0) +
                                        " % of its peak at the end: it has not broken; "
                                        "raise run.t_end");
            out.push_back(peak * per_newton);
        }
        return out;
    };
    auto mean = [](const std::vector<double>& v) {
        double m = 0.0;
        for (const double x : v)
            m += x;
        return m / static_cast<double>(v.size());
    };
    auto scatter = [&](const std::vector<double>& v) {
        const double m = mean(v);
        double var = 0.0;
        for (const double x : v)
            var += (x - m) * (x - m);
        return v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) / m : 0.0;
    };
    auto note = [&](const std::string& what, double micro, double m, double target) {
        std::ostringstream os;
        os.precision(5);
        os << what << ": sigma_f_mu " << micro / 1e6 << " MPa -> " << m / 1e6 << " MPa over "
           << seeds.size() << " packing(s) (target " << target / 1e6 << " MPa)";
        tests.note(os.str());
    };

    const double target = values.front();
    double micro = micro0;
    std::vector<double> reached;
    nlohmann::json rounds = nlohmann::json::array();
    for (int round = 1;; ++round) {
        reached = strengths(micro / micro0, {"micro.failure_stress=" + exact(micro)});
        const double m = mean(reached);
        note("strength round " + std::to_string(round), micro, m, target);
        rounds.push_back({{"failure_stress_Pa", micro}, {"strengths_Pa", reached}});
        if (std::abs(m / target - 1.0) <= tolerance) break;
        if (round == 6)
            throw std::runtime_error("strength calibration: still " +
                                     std::to_string(100.0 * (m / target - 1.0)) +
                                     " % from the target after 6 rounds");
        micro *= target / m;
    }
    const double ratio = mean(reached) / micro;
    std::vector<double> micro_table;
    for (const double v : values)
        micro_table.push_back(v / ratio);
    nlohmann::json j = {{"target_strength_Pa", target},
                        {"failure_stress_Pa", micro},
                        {"reached_strength_Pa", mean(reached)},
                        {"strengths_Pa", reached},
                        {"seeds", seeds},
                        {"scatter", scatter(reached)},
                        {"macro_over_micro", ratio},
                        {"rounds", rounds},
                        {"failure_stress_temperatures", temps},
                        {"failure_stress_values", micro_table}};
    if (temps.size() > 1) {
        // The check: the case heated uniformly to the last temperature, its beams'
        // stiffness and strength following their temperature.
        auto effects = c.strings("effects.list");
        for (const char* e : {"conduction", "temperature_stiffness", "temperature_strength"})
            if (std::find(effects.begin(), effects.end(), e) == effects.end()) effects.push_back(e);
        std::string list = "effects.list=[";
        for (const auto& e : effects)
            list += "\"" + e + "\",";
        list.back() = ']';
        const double hot_target = values.back(), hot_micro = micro_table.back();
        // Softer hot beams need more displacement to the same stress: half as much
        // time again lets the sample break.
        const auto hot = strengths(hot_micro / micro0,
                                   {list, "thermal.initial_temperature=" + exact(temps.back()),
                                    "run.t_end=" + exact(1.5 * c.real("run.t_end")),
                                    list_override("micro.failure_stress_temperatures", temps),
                                    list_override("micro.failure_stress_values", micro_table)});
        note("check at " + exact(temps.back()) + " C", hot_micro, mean(hot), hot_target);
        j["check_temperature_C"] = temps.back();
        j["check_target_Pa"] = hot_target;
        j["check_strengths_Pa"] = hot;
        j["check_reached_Pa"] = mean(hot);
    }
    tests.done("(" + std::to_string(n) + " strength tests)");
    j["strength_tests"] = n;
    return j;
}

} // namespace

fs::path calibrate_case(const RunOptions& options) {
    Prepared prep = prepare(options);
    const core::CaseFile& c = prep.c;
    const std::string test = c.string("calibration.test");
    const auto kind = prep.packing.shape.kind;
    if (kind != core::ShapeKind::Box && kind != core::ShapeKind::Cylinder)
        c.fail("body.shape", "a calibration needs a box or a cylinder sample");
    if (!test.empty() && prep.effects.empty())
        c.fail("calibration.test",
               test + ": the calibration runs this case, which lists no effects");
    const auto t0 = std::chrono::steady_clock::now();
    core::Progress tests("calibration", options.quiet);
    fs::create_directories(prep.out);
    nlohmann::json j = test == "conduction" ? calibrate_conduction(options, prep, tests)
                       : test == "strength" ? calibrate_strength(options, prep, tests)
                                            : calibrate_beams(options, prep, tests);
    j["case"] = c.string("case.name");
    j["test"] = test.empty() ? "built-in tensile" : test;
    j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_json_atomically(j, prep.out / "calibration.json");
    return prep.out / "calibration.json";
}

} // namespace abrade::coupling
