// `abrade calibrate`: the beams' r_mu and E_mu fitted to a macro E and nu by tensile
// tests, or the thermal radius ratio fitted to a macro conductivity by a conduction
// bar. The tests are either built in (the virtual tensile test on the case's body) or
// the case itself, run once per trial like `abrade run` (calibration.test), so what
// calibrates is a scene a user can read, run and change.
#include "core/errors.hpp"
#include "core/progress.hpp"
#include "coupling/run_prepare.hpp"
#include "mechanics/tensile_calibration.hpp"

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
                                            : calibrate_beams(options, prep, tests);
    j["case"] = c.string("case.name");
    j["test"] = test.empty() ? "built-in tensile" : test;
    j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_json_atomically(j, prep.out / "calibration.json");
    return prep.out / "calibration.json";
}

} // namespace abrade::coupling
