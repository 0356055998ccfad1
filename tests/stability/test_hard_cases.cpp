// The stability suite (issue 9): hard cases from cases/stability/, each with what it
// must show. A run either gives finite, trustworthy numbers or stops with exit
// code 3 and a diagnosis; every number written stays finite.
#include "tests/test_util.hpp"
#include "viz/h5_handle.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

using namespace abrade::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct CaseRun {
    CommandResult r;
    fs::path dir;
    json summary;
};

CaseRun run_case(const std::string& name, const std::string& extra = "") {
    CaseRun out;
    out.dir = temp_dir("stab_" + name);
    out.r = run_abrade("run " + (source_dir() / "cases/stability" / (name + ".toml")).string() +
                       " -q -o " + out.dir.string() + " " + extra);
    if (fs::exists(out.dir / "summary.json"))
        out.summary = json::parse(read_file(out.dir / "summary.json"));
    return out;
}

// Every cell of series.csv parses to a finite number; every number in the summary
// is finite (JSON has no NaN: nlohmann writes one as null, so no null either, but
// for a wear onset that never came).
void expect_all_finite(const CaseRun& run) {
    std::istringstream in(read_file(run.dir / "series.csv"));
    std::string line, cell;
    std::getline(in, line);
    int cells = 0;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        while (std::getline(row, cell, ',')) {
            EXPECT_TRUE(std::isfinite(std::stod(cell))) << cell << " in " << line;
            ++cells;
        }
    }
    EXPECT_GT(cells, 0);
    std::function<void(const json&, const std::string&)> walk = [&](const json& j,
                                                                    const std::string& key) {
        if (j.is_object())
            for (const auto& [k, v] : j.items())
                walk(v, k);
        else if (j.is_array())
            for (const auto& v : j)
                walk(v, key);
        else if (j.is_null()) {
            EXPECT_EQ(key, "wear_onset_ms") << "null (a NaN?) at " << key;
        } else if (j.is_number_float()) {
            EXPECT_TRUE(std::isfinite(j.get<double>())) << key;
        }
    };
    walk(run.summary, "");
}

// A warning said on stderr and first in summary.json's warnings.
void expect_warned(const CaseRun& run, const std::string& said) {
    EXPECT_NE(run.r.output.find("abrade: warning: "), std::string::npos) << run.r.output;
    EXPECT_NE(run.r.output.find(said), std::string::npos) << run.r.output;
    ASSERT_TRUE(run.summary.contains("warnings")) << run.summary.dump();
    EXPECT_NE(run.summary["warnings"][0].get<std::string>().find(said), std::string::npos)
        << run.summary["warnings"];
}

} // namespace

// 1. A step six times the critical estimate: caught, exit 3, element and time named.
TEST(StabilitySuite, StepAboveCriticalStopsWithDiagnosis) {
    const CaseRun run = run_case("step_above_critical");
    EXPECT_EQ(run.r.exit_code, 3) << run.r.output;
    for (const char* s :
         {"above the critical estimate", "unstable integration", "fastest element", "at t = "})
        EXPECT_NE(run.r.output.find(s), std::string::npos) << s << "\n" << run.r.output;
    EXPECT_EQ(run.summary["status"], "numerical_failure");
    EXPECT_NE(run.summary["error"].get<std::string>().find("unstable integration"),
              std::string::npos);
    expect_all_finite(run); // what was written before the failure
}

// 1b. The same in the physical scene's settling stage (the load ramped on with
// damping): caught there by the energy watch, exit 3, the stage named. Before, the
// lattice blew up between the settling's checks and the contact list's grid died of
// std::bad_alloc.
TEST(StabilitySuite, StepAboveCriticalWhileSettlingStopsWithDiagnosis) {
    const CaseRun run = run_case("settle_step_above_critical");
    EXPECT_EQ(run.r.exit_code, 3) << run.r.output;
    for (const char* s : {"above the critical estimate", "settling: unstable integration",
                          "fastest element", "at t = "})
        EXPECT_NE(run.r.output.find(s), std::string::npos) << s << "\n" << run.r.output;
    EXPECT_EQ(run.summary["status"], "numerical_failure");
    EXPECT_NE(run.summary["error"].get<std::string>().find("settling: unstable integration"),
              std::string::npos);
}

// 1b'. A contact too soft for its load: the elements sank through the workpiece's
// surface while the load came on, and the run slid on and reported a wear. It is
// warned of from half an element's radius and stopped at the whole of it.
TEST(StabilitySuite, AContactTooSoftForTheLoadStopsWithDiagnosis) {
    const CaseRun run = run_case("soft_contact");
    EXPECT_EQ(run.r.exit_code, 3) << run.r.output;
    for (const char* s : {"where a linear contact is meant for small overlaps",
                          "settling: contact overlap past its meaning", "overlaps the workpiece",
                          "raise contact.stiffness"})
        EXPECT_NE(run.r.output.find(s), std::string::npos) << s << "\n" << run.r.output;
    EXPECT_EQ(run.summary["status"], "numerical_failure");
    EXPECT_NE(run.summary["error"].get<std::string>().find("contact overlap past its meaning"),
              std::string::npos);
    // Twenty times stiffer, the deepest overlap stays under the radius: the run ends,
    // warned of while it ran and in summary.json.
    const CaseRun stiffer = run_case("soft_contact", "--set contact.stiffness=2e4");
    EXPECT_EQ(stiffer.r.exit_code, 0) << stiffer.r.output;
    const double depth = stiffer.summary["contact_depth_max"].get<double>();
    EXPECT_GE(depth, 0.5);
    EXPECT_LT(depth, 1.0);
    EXPECT_NE(stiffer.r.output.find("where a linear contact is meant for small overlaps"),
              std::string::npos)
        << stiffer.r.output;
    ASSERT_TRUE(stiffer.summary.contains("warnings"));
    EXPECT_NE(stiffer.summary["warnings"].dump().find("contact_depth_max"), std::string::npos)
        << stiffer.summary["warnings"].dump();
    expect_all_finite(stiffer);
}

// 1b''. Strong viscous damping (damping.viscous = 1e9 /s, a drag that stops an element
// in a nanosecond): the explicit kick is stable only below 2 / beta, which the critical
// estimate did not know (3.5e-5 s against 2e-9 s), so the run blew up at its first
// energy check. The estimate now takes the damping: the run completes, and a step set
// above it is warned of and said to be the likelier cause of the failure.
TEST(StabilitySuite, StrongViscousDampingSetsTheStep) {
    const fs::path dir = temp_dir("stab_viscous");
    const std::string heated = (source_dir() / "tests/data/heated_cap_small.toml").string();
    const auto r = run_abrade("run " + heated + " -q -o " + dir.string() +
                              " --set damping.viscous=1e9 --set run.t_end=2e-6");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const json s = json::parse(read_file(dir / "summary.json"));
    EXPECT_LE(s["dt_critical_estimate_s"].get<double>(), 2.0 / 1e9);
    EXPECT_GT(s["dt_critical_estimate_s"].get<double>(), 0.99 * 2.0 / 1e9);
    EXPECT_LE(s["dt_s"].get<double>(), 0.1 * 2.0 / 1e9 * (1 + 1e-12));
    const auto over = run_abrade("run " + heated + " -q -o " + (dir / "over").string() +
                                 " --set damping.viscous=1e9 --set run.dt=3e-6");
    EXPECT_EQ(over.exit_code, 3) << over.output;
    EXPECT_NE(over.output.find("is above the critical estimate 2e-09 s (element"),
              std::string::npos)
        << over.output;
    EXPECT_NE(over.output.find("with damping.viscous"), std::string::npos) << over.output;
}

// 1c. Energy the watch does not book: an expansion coefficient of 1e-2 /K (a thermal
// strain of order one) raises the beams' energy past 100x the load's work. The
// diagnosis names the expansion beside the integration.
TEST(StabilitySuite, EnergyFromThermalExpansionIsNamedInTheDiagnosis) {
    const fs::path dir = temp_dir("stab_expansion");
    const auto r = run_abrade(
        "run " + (source_dir() / "cases/study/small_coupled.toml").string() + " -q -o " +
        dir.string() +
        " --set 'effects.list=[\"beams\", \"failure\", \"plane_contact\", \"friction\", "
        "\"pair_contact\", \"adhesion\", \"load\", \"conduction\", \"convection\", "
        "\"flux\", \"thermal_expansion\"]' --set 'material.expansion_coefficients=[1e-2, "
        "1e-2, 1e-2, 1e-2, 1e-2, 1e-2]'");
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("unstable integration"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(or the beams' thermal expansion, whose energy the watch does not "
                            "book)"),
              std::string::npos)
        << r.output;
}

// 2. Stiffness contrast 1000: the step follows the stiff zone, the run ends quietly.
TEST(StabilitySuite, StiffnessContrastOf1000StaysStable) {
    const CaseRun run = run_case("stiffness_contrast");
    ASSERT_EQ(run.r.exit_code, 0) << run.r.output;
    // The step follows the stiff top: between that of a body stiff everywhere and,
    // well below, that of a body soft everywhere (there the contacts set it).
    const CaseRun stiff = run_case("stiffness_contrast", "--set micro.youngs_modulus_hot=4015e9");
    const CaseRun soft = run_case("stiffness_contrast", "--set micro.youngs_modulus=4.015e9");
    ASSERT_EQ(stiff.r.exit_code, 0) << stiff.r.output;
    ASSERT_EQ(soft.r.exit_code, 0) << soft.r.output;
    const double dt = run.summary["dt_s"];
    EXPECT_GE(dt, stiff.summary["dt_s"].get<double>());
    EXPECT_LT(dt, 0.5 * soft.summary["dt_s"].get<double>());
    EXPECT_EQ(run.summary["status"], "completed");
    expect_all_finite(run);
}

// 3. Tiny elements, a very stiff heat system: CVODE converges with steps far above
// the explicit limit, its cost is reported, the energy balance holds; the explicit
// solver on it is warned of.
TEST(StabilitySuite, TinyElementsStiffThermalConverges) {
    const CaseRun run = run_case("tiny_elements_thermal");
    ASSERT_EQ(run.r.exit_code, 0) << run.r.output;
    const double t_end = run.summary["t_end_s"], limit = run.summary["explicit_limit_s"];
    const long steps = run.summary["cvode"]["steps"];
    EXPECT_GT(run.summary["n_elements"].get<int>(), 4000);
    EXPECT_LT(static_cast<double>(steps), 0.1 * t_end / limit)
        << "CVODE steps against " << t_end / limit << " explicit steps";
    EXPECT_TRUE(run.summary["stage_wall_s"].contains("thermal_solve"));
    const double in = run.summary["energy_in_J"], stored = run.summary["enthalpy_J"];
    EXPECT_NEAR(stored, in, 1e-3 * in);
    expect_all_finite(run);
    EXPECT_FALSE(run.summary.contains("warnings")) << run.summary["warnings"];
    // The explicit solver on it (a tenth of the time: one interval) takes some 19,000
    // steps an interval: it runs, its books close, and the run says what it costs.
    const CaseRun slow = run_case("tiny_elements_thermal", "--set thermal.solver=explicit "
                                                           "--set run.t_end=0.1ms");
    ASSERT_EQ(slow.r.exit_code, 0) << slow.r.output;
    const std::string said = "steps (a stiff network";
    expect_warned(slow, said);
    const double slow_in = slow.summary["energy_in_J"];
    EXPECT_NEAR(slow.summary["enthalpy_J"].get<double>(), slow_in, 1e-9 * slow_in);
    expect_all_finite(slow);
}

// 4. Heat past the property tables (last point 650 C): held constant outside, the run
// goes on, finite, energy balanced.
TEST(StabilitySuite, HeatPastThePropertyTables) {
    const CaseRun run = run_case("heat_past_tables");
    ASSERT_EQ(run.r.exit_code, 0) << run.r.output;
    EXPECT_GT(run.summary["peak_temperature_C"].get<double>(), 2000.0);
    const double in = run.summary["energy_in_J"], stored = run.summary["enthalpy_J"];
    EXPECT_NEAR(stored, in, 1e-3 * in);
    expect_all_finite(run);
    // Past alumina's melting point without the melting effect: said on stderr and in
    // the summary, not only stored.
    const std::string warning = "is above material.melting_temperature (2072 C)";
    EXPECT_NE(run.r.output.find("abrade: warning: peak temperature"), std::string::npos)
        << run.r.output;
    expect_warned(run, warning);
    // Below it, nothing is said.
    const CaseRun mild = run_case("heat_past_tables", "--set thermal.flux=2e8");
    ASSERT_EQ(mild.r.exit_code, 0) << mild.r.output;
    EXPECT_LT(mild.summary["peak_temperature_C"].get<double>(), 2072.0);
    EXPECT_FALSE(mild.summary.contains("warnings"));
    EXPECT_EQ(mild.r.output.find("warning"), std::string::npos) << mild.r.output;
    // The same with CVODE held far too loosely (an absolute tolerance of 1000 K): the
    // books no longer close, and the run says so.
    const CaseRun loose = run_case("heat_past_tables", "--set thermal.flux=2e8 "
                                                       "--set thermal.atol=1000");
    ASSERT_EQ(loose.r.exit_code, 0) << loose.r.output;
    EXPECT_GT(loose.summary["thermal_energy_balance_error"].get<double>(), 1e-2);
    const std::string books = "the heat's books close only within";
    EXPECT_NE(loose.r.output.find(books), std::string::npos) << loose.r.output;
    const auto& said = loose.summary["warnings"];
    EXPECT_TRUE(std::any_of(said.begin(), said.end(), [&](const json& w) {
        return w.get<std::string>().find(books) != std::string::npos;
    })) << said;
}

// 5. A cascade: nearly every beam breaks; the third body keeps behaving.
TEST(StabilitySuite, CascadeOfBreakingBeams) {
    const CaseRun run = run_case("cascade");
    ASSERT_EQ(run.r.exit_code, 0) << run.r.output;
    const double n = run.summary["n_elements"], beams = run.summary["n_beams"];
    EXPECT_GT(run.summary["broken_beams"].get<double>(), 0.9 * beams);
    EXPECT_GT(run.summary["third_body_count"].get<double>(), 0.9 * n);
    EXPECT_EQ(run.summary["escaped_elements"], 0) << "the loose elements stay together";
    expect_all_finite(run);
}

// 5b. Outputs the disk cannot hold: refused before any work (exit 2, the key named,
// nothing written), where a run would fill the disk and fail there. 1e8 outputs of
// a 290-element cap are terabytes on any disk. An output interval below the step is
// legal, and said.
TEST(StabilitySuite, OutputsTheDiskCannotHoldAreRefusedBeforeTheRun) {
    const CaseRun huge = run_case("cascade", "--set run.t_end=1e3 --set run.output_interval=1e-5");
    EXPECT_EQ(huge.r.exit_code, 2) << huge.r.output;
    for (const char* s : {"run.output_interval", "outputs of the fields would take about",
                          "GB free under", "output.results_h5 = false"})
        EXPECT_NE(huge.r.output.find(s), std::string::npos) << s << "\n" << huge.r.output;
    EXPECT_FALSE(fs::exists(huge.dir / "summary.json"));
    const CaseRun often = run_case("cascade", "--set run.t_end=2e-5 --set run.output_interval=1e-7 "
                                              "--set output.vtk=false");
    ASSERT_EQ(often.r.exit_code, 0) << often.r.output;
    const std::string said = "is below the time step";
    expect_warned(often, said);
}

// 5c. Pair contacts 2,600 times stiffer than the beams: a compressed pair whose beam
// breaks hands its compression to the contact and gains that much elastic energy,
// which the energy watch stops at any time step. The setup says why beforehand.
TEST(StabilitySuite, ContactsFarStifferThanTheBeamsAreWarnedOf) {
    const CaseRun stiff = run_case("cascade", "--set contact.stiffness=1e10");
    const std::string said = "contact.stiffness 1e+10 N/m is";
    EXPECT_NE(stiff.r.output.find("abrade: warning: " + said), std::string::npos) << stiff.r.output;
    expect_warned(stiff, said);
    const CaseRun usual = run_case("cascade");
    EXPECT_EQ(usual.r.output.find("contact.stiffness"), std::string::npos) << usual.r.output;
}

// 6. Elements that fly off leave cleanly and are counted; the energy they carry
// away came from the packing's overlaps (restitution 1), not from nowhere.
TEST(StabilitySuite, ElementsThatFlyOffLeaveCleanly) {
    const CaseRun run = run_case("fly_off");
    ASSERT_EQ(run.r.exit_code, 0) << run.r.output;
    const long escaped = run.summary["escaped_elements"];
    EXPECT_GT(escaped, 10);
    const double stored = run.summary["contact_energy_at_start_J"];
    const double carried = run.summary["escaped_kinetic_energy_J"];
    EXPECT_GT(carried, 0.0);
    // What is still moving plus what left is at most what the overlaps held.
    std::istringstream in(read_file(run.dir / "series.csv"));
    std::string line, last;
    while (std::getline(in, line))
        last = line;
    const double ke_now = std::stod(last.substr(last.rfind(',', last.rfind(',') - 1) + 1));
    EXPECT_LE(carried + ke_now, 1.001 * stored);
    EXPECT_EQ(std::stol(last.substr(last.rfind(',') + 1)), escaped) << "series counts them";
    expect_all_finite(run);
}

// 7. Elements with no beams from the start: the run goes on; they are never wear.
TEST(StabilitySuite, ElementsWithoutBeamsFromTheStart) {
    const CaseRun run = run_case("element_without_beams");
    ASSERT_EQ(run.r.exit_code, 0) << run.r.output;
    EXPECT_GT(run.summary["elements_without_beams"].get<int>(), 0);
    // A third-body element had beams: the count is at most those that had.
    EXPECT_LE(run.summary["third_body_count"].get<int>(),
              run.summary["n_elements"].get<int>() -
                  run.summary["elements_without_beams"].get<int>());
    EXPECT_LT(run.summary["thermal_energy_balance_error"].get<double>(), 1e-3);
    expect_all_finite(run);
}

// 8. The coarsest coupling interval (1000 steps): the heat balance holds within 0.1 %.
TEST(StabilitySuite, CoarsestCouplingIntervalKeepsTheHeatBalance) {
    const CaseRun run = run_case("coarse_coupling");
    ASSERT_EQ(run.r.exit_code, 0) << run.r.output;
    EXPECT_EQ(run.summary["coupling_interval_steps"], 1000);
    EXPECT_GE(run.summary["steps"].get<long>(), 5000) << "several intervals";
    EXPECT_LT(run.summary["thermal_energy_balance_error"].get<double>(), 1e-3);
    expect_all_finite(run);
    EXPECT_FALSE(run.summary.contains("warnings"));
    // An interval as long as the run: legal, but the two fields meet only at its end,
    // which the run says.
    const long steps = run.summary["steps"].get<long>();
    const CaseRun once =
        run_case("coarse_coupling", "--set coupling.interval=" + std::to_string(steps));
    ASSERT_EQ(once.r.exit_code, 0) << once.r.output;
    const std::string said =
        "coupling.interval (" + std::to_string(steps) + " steps) is not shorter than the run";
    EXPECT_NE(once.r.output.find("abrade: warning: " + said), std::string::npos) << once.r.output;
    expect_warned(once, said);
}

// 9. CVODE out of steps: exit 3 with its diagnosis and the time.
TEST(StabilitySuite, CvodeThatCannotFinishStopsWithItsDiagnosis) {
    const CaseRun run = run_case("cvode_too_much_work");
    EXPECT_EQ(run.r.exit_code, 3) << run.r.output;
    EXPECT_NE(run.r.output.find("CV_TOO_MUCH_WORK"), std::string::npos) << run.r.output;
    EXPECT_NE(run.r.output.find("CVODE failed at t = "), std::string::npos) << run.r.output;
    EXPECT_EQ(run.summary["status"], "numerical_failure");
    expect_all_finite(run);
}

// 10. A wide range of sizes: the step follows the smallest, the run stays stable.
TEST(StabilitySuite, WideRangeOfElementSizes) {
    const CaseRun run = run_case("wide_size_range");
    ASSERT_EQ(run.r.exit_code, 0) << run.r.output;
    const CaseRun narrow = run_case("wide_size_range", "--set body.dispersion=0.1");
    ASSERT_EQ(narrow.r.exit_code, 0) << narrow.r.output;
    EXPECT_LT(run.summary["dt_s"].get<double>(), 0.5 * narrow.summary["dt_s"].get<double>());
    expect_all_finite(run);
}

// 11. A NaN in the state is caught within the step it appears (a test hook puts one
// into a force), naming the field, the element and the time; what was written
// before stays readable, results.h5 included.
TEST(StabilitySuite, NanInTheStateIsCaughtInItsStep) {
    const fs::path dir = temp_dir("stab_nan");
    CaseRun run;
    run.dir = dir;
    run.r = run_command("ABRADE_TEST_INJECT_NAN=37 " + std::string(ABRADE_EXE) + " run " +
                        (source_dir() / "cases/stability/cascade.toml").string() + " -q -o " +
                        dir.string());
    run.summary = json::parse(read_file(dir / "summary.json"));
    EXPECT_EQ(run.r.exit_code, 3) << run.r.output;
    const std::string want = "non-finite force (nan, ";
    EXPECT_NE(run.r.output.find(want), std::string::npos) << run.r.output;
    EXPECT_NE(run.r.output.find("(step 37)"), std::string::npos) << run.r.output;
    EXPECT_NE(run.r.output.find("of element 145"), std::string::npos) << run.r.output;
    EXPECT_EQ(run.summary["status"], "numerical_failure");
    expect_all_finite(run);
    namespace h5 = abrade::viz::h5;
    const auto f = h5::open_file((dir / "results.h5").string());
    EXPECT_GE(h5::read_doubles(f, "series/time").size(), 1u);
}

// A contact stiffness with a typo (1e20 N/m) steps 4e-16 s: the main job would settle
// for months without a word. The step count is said at setup (and the settling shows
// its pace, and stops on a signal: Restart.SigtermWhileSettling...); here settle.max_time
// ends it at once, with exit 3.
TEST(StabilitySuite, AStepTooShortToEndIsSaidAtSetup) {
    CaseRun run;
    run.dir = temp_dir("stab_short_step");
    run.r = run_abrade("run " + (source_dir() / "cases/grain_coupled_wfa.toml").string() +
                       " -q -o " + run.dir.string() +
                       " --set output.vtk=false --set contact.stiffness=1e20"
                       " --set settle.max_time=1e-13");
    EXPECT_EQ(run.r.exit_code, 3) << run.r.output;
    EXPECT_NE(run.r.output.find("element-steps (the main job's"), std::string::npos)
        << run.r.output;
    run.summary = json::parse(read_file(run.dir / "summary.json"));
    const auto& w = run.summary["warnings"];
    EXPECT_TRUE(std::any_of(w.begin(), w.end(), [](const json& s) {
        return s.get<std::string>().find("element-steps") != std::string::npos;
    })) << w;
    // The main job itself is far from it.
    const CaseRun main = run_case("../grain_coupled_wfa", "--set run.t_end=1e-30 "
                                                          "--set output.vtk=false");
    EXPECT_EQ(main.r.output.find("element-steps"), std::string::npos) << main.r.output;
}
