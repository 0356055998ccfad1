// Issue 19's prediction (label study: the two calibrated half spheres, 41,671 elements
// each, run at once on one thread each, about 40 minutes; CI leaves it out, run it
// with ctest --test-dir build -L study -R Prediction): strength from material data
// (Munro's flexural and compressive tables over temperature) times the one fitted
// parameter, micro.failure_constant (0.51), fitted on the WFA tribometer's one-pass
// wear at 30 m/s; SG takes WFA's fit with its table 2.2 times WFA's. What must hold:
// SG wears less than WFA, the workpiece carries the load when sliding starts, and the
// heat is (1 - R_w) times the friction work less what the interface limit passes to
// the workpiece. The figures against the tribometer are printed, not asserted: near
// the fit the wear scatters by a factor of two between neighbouring strengths (0.5 /
// 0.51 / 0.53: 2.57 / 1.32 / 1.39e-4 mm3), so WFA's 1.32e-4 misses its 2.02e-4 by 35 %,
// and SG's prediction misses its 1.23e-4 by -95.5 % (docs/validation.md).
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
} // namespace

TEST(Prediction, SgWearsLessThanWfaFromWfasFit) {
    CaseRun wfa, sg;
    std::thread other([&] { sg = run_case_file("grain_calibrated_sg_half_sphere"); });
    wfa = run_case_file("grain_calibrated_wfa_half_sphere");
    other.join();
    const auto w = check(wfa, "WFA", 0.52), g = check(sg, "SG", 0.46);
    const double v_wfa = w["wear_volume_mm3"], v_sg = g["wear_volume_mm3"];
    std::printf("WFA against its tribometer %+.1f %% (2.02e-4 mm3, the fit's target); SG / WFA "
                "wear %.3f (tribometer 0.61); SG against its tribometer %+.1f %% (1.23e-4 mm3; "
                "the paper's model 15 %%)\n",
                100 * (v_wfa / 2.02e-4 - 1), v_sg / v_wfa, 100 * (v_sg / 1.23e-4 - 1));
    EXPECT_LT(v_sg, v_wfa);
}
