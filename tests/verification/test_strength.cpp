// Strength from virtual tests to failure (issue 19): the direct tension case
// (cases/verification/strength_tension.toml) pulled until it breaks, and `abrade
// calibrate` finding the micro failure stress that gives a macro strength. The
// scatter over packings, the size trend, compression and the three-point bend are a
// study (scripts/strength_study.sh, docs/validation.md), not tests; one ratio of the
// element-stress criterion is.
#include "tests/test_util.hpp"
#include "tests/verification/case_figures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
nlohmann::json read_json(const fs::path& p) {
    return nlohmann::json::parse(std::ifstream(p));
}

// A virtual test's peak force (N, the column's largest magnitude over the run) of the
// case c run with the given sets.
double peak_force(const std::string& c, const std::string& name, const std::string& sets,
                  const std::string& column) {
    const fs::path out = temp_dir(name);
    const auto r =
        run_abrade("run " + (source_dir() / c).string() + " -q -o " + out.string() + sets);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto s = read_json(out / "summary.json");
    return std::max(-s["measures_min"][column].get<double>(),
                    s["measures_max"][column].get<double>());
}
} // namespace

// One packing, to 267 MPa: the test is linear in the beams' strength, so the ratio of
// macro to micro strength of the first trial (at the paper's 1 GPa) predicts the
// answer within 2 %, and the calibration reaches its target within its tolerance.
TEST(StrengthTests, CalibrateScalesTheFailureStressToATensileStrength) {
    const fs::path file = source_dir() / "cases/verification/strength_tension.toml";
    const fs::path out = temp_dir("calibrate_strength");
    const auto r = run_abrade("calibrate " + file.string() + " -q -o " + out.string() +
                              " --set calibration.seeds=[1]");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = read_json(out / "calibration.json");
    const double target = j["target_strength_Pa"], reached = j["reached_strength_Pa"];
    const auto& first = j["rounds"][0];
    const double first_ratio =
        first["strengths_Pa"][0].get<double>() / first["failure_stress_Pa"].get<double>();
    const double ratio = j["macro_over_micro"];
    std::printf("tension, seed 1: %.2f MPa per GPa of sigma_f_mu at 1 GPa, %.2f at the "
                "calibrated %.0f MPa (%d runs); reached %.1f MPa (target %.1f)\n",
                first_ratio * 1e3, ratio * 1e3, j["failure_stress_Pa"].get<double>() / 1e6,
                j["strength_tests"].get<int>(), reached / 1e6, target / 1e6);
    EXPECT_NEAR(reached, target, 0.005 * target);
    EXPECT_NEAR(ratio, first_ratio, 0.02 * first_ratio);
    EXPECT_EQ(first["failure_stress_Pa"].get<double>(), 1e9);
}

// A run too short to break the sample is refused by name, not read as a strength.
TEST(StrengthTests, CalibrateRefusesASampleThatHasNotBroken) {
    const fs::path file = source_dir() / "cases/verification/strength_tension.toml";
    const fs::path out = temp_dir("calibrate_strength_short");
    const auto r = run_abrade("calibrate " + file.string() + " -q -o " + out.string() +
                              " --set calibration.seeds=[1] --set run.t_end=0.2e-6");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("it has not broken; raise run.t_end"), std::string::npos) << r.output;
}

// Without effect failure nothing breaks: refused before any trial, at effects.list (the
// case itself may run so, for its elastic part: the next test).
TEST(StrengthTests, CalibrateRefusesACaseWithoutFailure) {
    const fs::path file = source_dir() / "cases/verification/strength_tension.toml";
    const fs::path out = temp_dir("calibrate_without_failure");
    const auto r = run_abrade("calibrate " + file.string() + " -q -o " + out.string() +
                              " --set 'effects.list=[\"beams\"]'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("key 'effects.list': calibration.test = \"strength\" breaks its "
                            "sample: the case lists no effect failure"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out / "test_1"));
}

// run.stop_column ends a test to failure once the platen's force has fallen under half
// its peak after the first break: the rows written are the run to t_end's first rows,
// character for character, and its peak the same, at a fraction of the steps; its
// checkpoint continues it to t_end.
TEST(StrengthTests, StopsOnceBrokenWithThePeakOfTheWholeRun) {
    const std::string file = (source_dir() / "cases/verification/strength_tension.toml").string();
    const fs::path full = temp_dir("stop_full"), stop = temp_dir("stop_below_peak");
    ASSERT_EQ(run_abrade("run " + file + " -q -o " + full.string()).exit_code, 0);
    const auto r = run_abrade("run " + file + " -q -o " + stop.string() +
                              " --set run.stop_column=top.force_z_sum");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string all = read_file(full / "series.csv"), part = read_file(stop / "series.csv");
    ASSERT_LT(part.size(), all.size() / 2) << "it did not stop early";
    EXPECT_EQ(all.substr(0, part.size()), part);
    const auto a = read_json(full / "summary.json"), b = read_json(stop / "summary.json");
    const double peak = -a["measures_min"]["top.force_z_sum"].get<double>();
    EXPECT_EQ(b["stopped_below_peak"]["peak"].get<double>(), peak);
    EXPECT_EQ(-b["measures_min"]["top.force_z_sum"].get<double>(), peak);
    EXPECT_LT(std::abs(b["measures_final"]["top.force_z_sum"].get<double>()), 0.5 * peak);
    EXPECT_GT(b["broken_beams"].get<int>(), 0);
    EXPECT_FALSE(a.contains("stopped_below_peak"));
    // Its checkpoint continues to t_end as if it had never stopped.
    const fs::path on = temp_dir("stop_continued");
    const auto c = run_abrade("run " + file + " -q -o " + on.string() + " --restart " +
                              (stop / "checkpoint.h5").string());
    ASSERT_EQ(c.exit_code, 0) << c.output;
    EXPECT_EQ(read_file(on / "series.csv"), all);
}

// The tension case's platens are frictionless and their reaction is the beams' pull:
// before the first break the sample's stress over its middle's strain is the
// tensile case's E (443.5 GPa, a static test of the same body) within 1 % (local
// damping on a moving platen once doubled its reading: damping now skips held
// degrees of freedom).
TEST(StrengthTests, TensionIsQuasiStaticBeforeItBreaks) {
    const fs::path file = source_dir() / "cases/verification/strength_tension.toml";
    const fs::path out = temp_dir("strength_elastic");
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string() +
                              " --set run.t_end=0.3e-6 --set 'effects.list=[\"beams\"]'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path tensile = temp_dir("strength_elastic_static");
    const auto t = run_abrade("run " + (source_dir() / "cases/verification/tensile.toml").string() +
                              " -q -o " + tensile.string());
    ASSERT_EQ(t.exit_code, 0) << t.output;
    const double e_static = tensile_moduli(tensile / "series.csv", 3.6e-9).youngs_modulus;
    const double e = tensile_moduli(out / "series.csv", 3.6e-9).youngs_modulus;
    std::printf("pulled at 0.01 m/s: E %.1f GPa; static tensile case %.1f GPa\n", e / 1e9,
                e_static / 1e9);
    EXPECT_NEAR(e, e_static, 0.01 * e_static);
}

// The bend case carries the micro strength calibrated on alumina's flexural strength
// (Munro 1997: 380 MPa at 20 C, 300 MPa at 1,200 C): over three packings its
// flexural strength is within 5 % of the table at 20 C (as the case stands) and at
// 1,200 C (the bar heated uniformly, its beams' stiffness and strength following
// their temperature, the micro table the macro one over the ratio found cold).
TEST(StrengthTests, BendCalibratedOnAluminaHoldsItsTableColdAndHot) {
    const fs::path file = source_dir() / "cases/verification/strength_bend.toml";
    const fs::path out = temp_dir("calibrate_bend");
    const auto r = run_abrade("calibrate " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = read_json(out / "calibration.json");
    ASSERT_EQ(j["seeds"].size(), 3u);
    const double cold = j["rounds"][0]["strengths_Pa"][0].get<double>() +
                        j["rounds"][0]["strengths_Pa"][1].get<double>() +
                        j["rounds"][0]["strengths_Pa"][2].get<double>();
    const double hot = j["check_reached_Pa"];
    std::printf("bend at the case's %.1f MPa: %.1f MPa (target 380); at 1,200 C: %.1f MPa "
                "(target 300); scatter %.1f %%\n",
                j["rounds"][0]["failure_stress_Pa"].get<double>() / 1e6, cold / 3 / 1e6, hot / 1e6,
                100 * j["scatter"].get<double>());
    EXPECT_NEAR(cold / 3, 380e6, 0.05 * 380e6);
    EXPECT_EQ(j["check_temperature_C"].get<double>(), 1200.0);
    EXPECT_NEAR(hot, 300e6, 0.05 * 300e6);
}

// The element-stress criterion (m 20) tells compression from tension as a brittle solid
// does: the 60 um cube breaks in compression at more than five times its tensile
// strength (measured 7.2, 7.4 over three packings: docs/validation.md), where the beam criteria
// reach 1.5 (von Mises, Coulomb-Mohr on the fibres) and 3.2 (on the section). Each test at 0.1 GPa,
// the compression's platen four times faster (halving it moves the peak by -2 %).
TEST(StrengthTests, ElementStressCompressesFarAboveItsTension) {
    // Each run ends once its force has fallen under half its peak after the first
    // break (the peaks those of the runs to t_end, bit for bit).
    const std::string es = " --set micro.failure_criterion=element_stress"
                           " --set micro.compressive_ratio=20 --set micro.failure_stress=1e8"
                           " --set run.stop_column=top.force_z_sum";
    const auto peak = [&](const std::string& name, const std::string& extra) {
        return peak_force("cases/verification/strength_tension.toml", name, es + extra,
                          "top.force_z_sum") /
               3.6e-9;
    };
    const double tension = peak("element_stress_tension", " --set run.t_end=6e-6");
    const double compression =
        peak("element_stress_compression", " --set 'condition.pull.velocity=[0,0,-0.04]'"
                                           " --set run.t_end=14e-6");
    std::printf("element stress, m 20, 0.1 GPa: tension %.1f MPa, compression %.1f MPa: %.2f\n",
                tension / 1e6, compression / 1e6, compression / tension);
    EXPECT_GT(compression, 5.0 * tension);
    EXPECT_LT(tension, 1e8) << "no sample is stronger than its micro strength";
}

namespace {
// Two rings at compressive ratio m and 0.1 GPa, the means over packings 1-3 of the
// bend's flexural strength and the cube's compressive one (Pa). The platens' speeds
// scale the motion with the strength, so the strengths are linear in the micro one.
// Each run ends once its force has fallen under 70 % (bend; its halves still carry
// 65 % at 20 us) or 60 % (compression) of its peak after the first break: the peaks
// are those of the runs to t_end bit for bit, at half the time (measured once on both
// ratios' twelve runs).
struct TwoRingStrengths {
    double flexural = 0, compressive = 0;
};
TwoRingStrengths two_ring_strengths(double m, const std::string& name) {
    std::ostringstream es;
    es << " --set micro.failure_criterion=element_stress --set micro.stress_rings=2"
       << " --set micro.compressive_ratio=" << m << " --set micro.failure_stress=1e8";
    TwoRingStrengths mean;
    for (const int seed : {1, 2, 3}) {
        const std::string sets = es.str() + " --set body.seed=" + std::to_string(seed);
        mean.flexural += peak_force("cases/verification/strength_bend.toml", name + "_bend",
                                    sets + " --set 'condition.press.velocity=[0,0,-0.006]'"
                                           " --set run.t_end=20e-6"
                                           " --set run.stop_column=load.force_z_sum"
                                           " --set run.stop_below_peak=0.7",
                                    "load.force_z_sum") *
                         3.516e9 / 3;
        mean.compressive +=
            peak_force("cases/verification/strength_tension.toml", name + "_compression",
                       sets +
                           " --set 'condition.pull.velocity=[0,0,-0.04]' --set run.t_end=10e-6"
                           " --set run.stop_column=top.force_z_sum --set run.stop_below_peak=0.6",
                       "top.force_z_sum") /
            3.6e-9 / 3;
    }
    return mean;
}
} // namespace

// Two rings and m 500 (the prediction's criterion, cases/grain_calibrated_*): over three
// packings the compressive strength is alumina's 7.9 times its flexural one (Munro 1997:
// 3.0 GPa, 380 MPa) within 5 % (measured 7.73), so the micro strength calibrated on the
// flexural table gives the compressive one too.
TEST(StrengthTests, TwoRingsCompressAsAluminaOverItsFlexure) {
    const TwoRingStrengths s = two_ring_strengths(500, "rings");
    std::printf("two rings, m 500, 0.1 GPa, three packings: flexural %.1f MPa, compressive "
                "%.1f MPa: %.2f (alumina 7.9)\n",
                s.flexural / 1e6, s.compressive / 1e6, s.compressive / s.flexural);
    EXPECT_NEAR(s.compressive / s.flexural, 3.0e9 / 380e6, 0.05 * 3.0e9 / 380e6);
}

// Munro's hottest row (1,500 C: compressive 0.28 GPa, flexural 130 MPa) as the
// calibrated cases take it: m 4.8 (effect ductile_transition's table, mapped from his
// ratio 2.15) and the micro strength 73.65 MPa (cases/grain_calibrated_wfa_half_sphere.toml:
// his flexural 130 MPa over these packings' bend at m 4.8; with the brittle ratio found
// at 20 C, 69.8 MPa, the bend read 123.2 MPa, -5.2 %). Over three packings both macro
// strengths are within 5 % of his: the flexural the calibration's own check, the
// compressive (measured 281.1 MPa) the m table's.
TEST(StrengthTests, TwoRingsHoldMunrosHottestRow) {
    constexpr double micro = 73.65e6;
    const TwoRingStrengths s = two_ring_strengths(4.8, "hot");
    const double flexural = s.flexural * micro / 1e8, compressive = s.compressive * micro / 1e8;
    std::printf("two rings, m 4.8, micro 73.65 MPa, three packings: flexural %.1f MPa (Munro "
                "130), compressive %.1f MPa (280)\n",
                flexural / 1e6, compressive / 1e6);
    EXPECT_NEAR(flexural, 130e6, 0.05 * 130e6);
    EXPECT_NEAR(compressive, 280e6, 0.05 * 280e6);
}
