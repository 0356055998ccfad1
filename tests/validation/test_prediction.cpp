// Issue 19's prediction (label study; CI leaves it out, run it with ctest --test-dir
// build -L study -R Prediction): strength from material data (Munro's flexural and
// compressive tables over temperature) times the one fitted parameter,
// micro.failure_constant, fitted on the WFA tribometer's one-pass wear at 30 m/s; SG
// takes WFA's fit with its table 2.2 times WFA's. Two scenes, each with its own fit:
// the whole half spheres at the paper's load over their flat top (0.51; 41,671
// elements each, about 40 minutes) and the bottom zones at the tribometer's load,
// their cut loaded by Boussinesq's traction and draining into the grain above (effect
// cut_sink; about 5 minutes), each pair run at once
// on one thread each. What must hold: SG wears less than WFA, the workpiece carries
// the load when sliding starts, and the heat is (1 - R_w) times the friction work less
// what the interface limit passes to the workpiece. The figures against the
// tribometer are printed, not asserted: the wear scatters between neighbouring
// strengths and packings (docs/validation.md); the bottom zones' fit is on the mean
// over sixteen packings (scripts/ensemble.py), and this test runs the shipped one.
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <thread>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
struct CaseRun {
    fs::path out;
    CommandResult result;
};

CaseRun run_case_file(const char* name) {
    const fs::path file = source_dir() / "cases" / (std::string(name) + ".toml");
    CaseRun r{temp_dir(name), {}};
    r.result =
        run_abrade("run " + file.string() + " -q --set output.vtk=false -o " + r.out.string());
    return r;
}

nlohmann::json check(const CaseRun& r, const char* name, double partition) {
    EXPECT_EQ(r.result.exit_code, 0) << r.result.output;
    const auto s = nlohmann::json::parse(read_file(r.out / "summary.json"));
    std::printf("%s: wear %.4g mm3, height %.3g um, third body %d (%.1f %% from the contact), "
                "broken beams %d, friction work %.4g J, heat into the grain %.4g J, peak grain "
                "%.0f C, 200 C isotherm %.1f um, grain kinetic / elastic about its descent at "
                "most %.3g, enthalpy balance %.2g, wall %.0f s\n",
                name, s["wear_volume_mm3"].get<double>(), s["wear_height_um"].get<double>(),
                s["third_body_count"].get<int>(),
                100 * s["third_body_from_the_contact_share"].get<double>(),
                s["broken_beams"].get<int>(), s["friction_work_J"].get<double>(),
                s["friction_heat_J"].get<double>(), s["peak_grain_temperature_C"].get<double>(),
                s["isotherm_200C_height_um"].get<double>(),
                s["grain_internal_kinetic_to_elastic_max"].get<double>(),
                s["thermal_energy_balance_error"].get<double>(), s["wall_s"].get<double>());
    EXPECT_GE(s["settle_workpiece_share"].get<double>(), 0.99) << name;
    const double work = s["friction_work_J"];
    EXPECT_NEAR(s["friction_heat_J"].get<double>() + s["friction_heat_dropped_J"].get<double>() +
                    s["friction_heat_to_workpiece_J"].get<double>(),
                partition * work, 1e-6 * partition * work)
        << name;
    EXPECT_GT(s["wear_volume_mm3"].get<double>(), 0.0) << name;
    return s;
}

// Both grains of one scene at once; SG must wear less than WFA.
void predict(const char* wfa_case, const char* sg_case) {
    CaseRun wfa, sg;
    std::thread other([&] { sg = run_case_file(sg_case); });
    wfa = run_case_file(wfa_case);
    other.join();
    const auto w = check(wfa, "WFA", 0.52), g = check(sg, "SG", 0.46);
    const double v_wfa = w["wear_volume_mm3"], v_sg = g["wear_volume_mm3"];
    std::printf("WFA against its tribometer %+.1f %% (2.02e-4 mm3, the fit's target); SG / WFA "
                "wear %.3f (tribometer 0.61); SG against its tribometer %+.1f %% (1.23e-4 mm3; "
                "the paper's model 15 %%)\n",
                100 * (v_wfa / 2.02e-4 - 1), v_sg / v_wfa, 100 * (v_sg / 1.23e-4 - 1));
    EXPECT_LT(v_sg, v_wfa);
}
} // namespace

TEST(Prediction, SgWearsLessThanWfaFromWfasFit) {
    predict("grain_calibrated_wfa_half_sphere", "grain_calibrated_sg_half_sphere");
}

TEST(Prediction, BottomZoneSgWearsLessThanWfaFromWfasFit) {
    predict("grain_calibrated_wfa", "grain_calibrated_sg");
}
