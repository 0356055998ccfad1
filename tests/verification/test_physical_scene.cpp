// The parts of the physical wear scene (issue 18) on a small cap
// (tests/data/physical_small.toml): wave mass scaling, the settled start, heat from
// the friction's work, melting.
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
nlohmann::json run(const std::string& name, const std::string& sets = "") {
    const fs::path file = source_dir() / "tests/data/physical_small.toml";
    const fs::path out = temp_dir(name);
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string() + sets);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return nlohmann::json::parse(read_file(out / "summary.json"));
}
} // namespace

TEST(PhysicalScene, SettledFrictionHeatedScene) {
    const nlohmann::json s = run("physical_small");
    // Mass scaling: the compression wave crosses the body in 1/50 of the contact time.
    EXPECT_NEAR(s["wave_transit_s"].get<double>(), 0.02 * 0.85e-3, 1e-12 * 0.85e-3);
    // Settled: the workpiece carries the load when sliding starts.
    EXPECT_GE(s["settle_workpiece_share"].get<double>(), 0.99);
    EXPECT_LT(s["settle_residual"].get<double>(), 1e-3);
    // Heat: (1 - R_w) times the applied friction's work, to 1e-6, none lost.
    const double work = s["friction_work_J"], heat = s["friction_heat_J"];
    const double dropped = s["friction_heat_dropped_J"];
    std::printf("friction work %.6g J, heat %.6g J (dropped %.3g), (1 - R_w) = %.6f; kinetic "
                "to elastic at most %.3g; contact period %.3g s against the wave's %.3g s\n",
                work, heat, dropped, heat / work, s["kinetic_to_elastic_max"].get<double>(),
                s["settle_contact_period_s"].get<double>(), s["wave_transit_s"].get<double>());
    EXPECT_GT(work, 0.0);
    EXPECT_NEAR(heat + dropped, 0.52 * work, 1e-6 * 0.52 * work);
    EXPECT_EQ(dropped, 0.0);
    EXPECT_LT(s["thermal_energy_balance_error"].get<double>(), 1e-4);
    EXPECT_GT(s["peak_temperature_C"].get<double>(), 200.0);
}

TEST(PhysicalScene, ElementsPastMeltingLeaveTheBody) {
    const nlohmann::json s = run("physical_melting", " --set material.melting_temperature=300");
    const double melted = s["melted_elements"], gone = s["carried_off_elements"];
    std::printf("melted %g elements, %g carried off (the hottest at %.1f C); peak of the intact "
                "grain %.1f C, of the third body left %s C\n",
                melted, gone, s.value("carried_off_hottest_C", 0.0),
                s["peak_grain_temperature_C"].get<double>(),
                s["peak_third_body_temperature_C"].dump().c_str());
    EXPECT_GT(melted, 0);
    EXPECT_GE(s["third_body_count"].get<double>(), melted);
    EXPECT_GE(gone, melted); // a molten element does not stay as third body either
    // Checked at every coupling boundary: no element left in the scene stays above it.
    EXPECT_LE(s["peak_grain_temperature_C"].get<double>(), 300.0);
    if (!s["peak_third_body_temperature_C"].is_null()) {
        EXPECT_LE(s["peak_third_body_temperature_C"].get<double>(), 300.0);
    }
}

TEST(PhysicalScene, MassScalingNoneIsTheRealDensity) {
    const fs::path file = source_dir() / "tests/data/physical_small.toml";
    const fs::path out = temp_dir("physical_none");
    // Real density: a step some 4,000 times shorter; a few steps show the density.
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string() +
                              " --set micro.mass_scaling=none --set run.t_end=1e-9 "
                              "--set 'effects.list=[\"beams\", \"plane_contact\", \"load\"]'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
    EXPECT_EQ(s["micro_density_kg_m3"].get<double>(), 3900.0);
}

// servo_descent: the grain's descent follows its force balance without the scaled
// mass's inertia, so it settles within one period of the bounce the inertial grain
// makes on its contact springs (settle_contact_period_s; without the servo it rings
// for several, 1.96 ms against 0.52 ms), and the same heat conservation holds.
TEST(PhysicalScene, ServoSettlesTheGrainWithoutItsInertia) {
    const nlohmann::json s =
        run("physical_servo",
            " --set 'effects.list=[\"beams\", \"failure\", \"plane_contact\", \"friction\", "
            "\"pair_contact\", \"adhesion\", \"load\", \"servo_descent\", \"settling\", "
            "\"conduction\", \"contact_conduction\", \"friction_heating\", \"melting\", "
            "\"temperature_stiffness\", \"temperature_strength\"]'");
    const double settle = s["settle_time_s"], period = s["settle_contact_period_s"];
    std::printf("settled in %.3g s (%g steps) against the inertial grain's contact period "
                "%.3g s; fastest descent %.3g m/s; grain kinetic / elastic at most %.3g "
                "(about its mean %.3g)\n",
                settle, s["settle_steps"].get<double>(), period,
                s["descent_fastest_m_s"].get<double>(),
                s["grain_kinetic_to_elastic_max"].get<double>(),
                s["grain_internal_kinetic_to_elastic_max"].get<double>());
    EXPECT_GE(s["settle_workpiece_share"].get<double>(), 0.99);
    EXPECT_LT(s["settle_residual"].get<double>(), 1e-3);
    EXPECT_LT(settle, period);
    EXPECT_LE(s["descent_fastest_m_s"].get<double>(), 1.0); // load.descent_speed
    const double work = s["friction_work_J"], heat = s["friction_heat_J"];
    EXPECT_NEAR(heat, 0.52 * work, 1e-6 * 0.52 * work);
}

// interface_limit: the interface runs no hotter than the workpiece's melting point
// (here set to 150 C, below what the scene reaches without it): the friction heat a
// touching element cannot take goes into the workpiece, and the books still close.
TEST(PhysicalScene, InterfaceLimitKeepsTheContactBelowTheWorkpiecesMelting) {
    const std::string effects =
        " --set 'effects.list=[\"beams\", \"failure\", \"plane_contact\", \"friction\", "
        "\"pair_contact\", \"adhesion\", \"load\", \"settling\", \"conduction\", "
        "\"contact_conduction\", \"friction_heating\", \"interface_limit\", \"melting\", "
        "\"temperature_stiffness\", \"temperature_strength\"]'";
    const nlohmann::json s =
        run("physical_interface", effects + " --set workpiece.melting_temperature=150");
    const double work = s["friction_work_J"], heat = s["friction_heat_J"];
    const double passed = s["friction_heat_to_workpiece_J"], dropped = s["friction_heat_dropped_J"];
    const double peak = s["peak_temperature_C"];
    std::printf("friction work %.6g J: into the grain %.6g J, to the workpiece %.6g J (dropped "
                "%.3g); peak %.2f C under the limit 150 C; balance %.3g\n",
                work, heat, passed, dropped, peak, s["thermal_energy_balance_error"].get<double>());
    EXPECT_GT(passed, 0.0);
    EXPECT_NEAR(heat + passed + dropped, 0.52 * work, 1e-6 * 0.52 * work);
    // The cap is a first-order prediction of each interval's end: the peak may pass
    // the limit by what the interval's change of conduction leaves (alumina conducts
    // less as it heats), within 5 % of the rise (measured: 2.1 K, 1.6 %).
    EXPECT_LT(peak, 150.0 + 0.05 * (150.0 - 20.0));
    EXPECT_GT(peak, 150.0 - 0.05 * (150.0 - 20.0));
    EXPECT_LT(s["thermal_energy_balance_error"].get<double>(), 1e-4);
}

// Effect debris_removal: the third body the sliding workpiece rubs leaves with it at
// each coupling boundary, worn but out of the scene; the books still close.
TEST(PhysicalScene, DebrisRemovalSweepsTheThirdBodyTheWorkpieceRubs) {
    const std::string effects =
        " --set 'effects.list=[\"beams\", \"failure\", \"plane_contact\", \"friction\", "
        "\"pair_contact\", \"adhesion\", \"load\", \"settling\", \"conduction\", "
        "\"contact_conduction\", \"friction_heating\", \"debris_removal\", "
        "\"temperature_stiffness\", \"temperature_strength\"]'";
    // The case as it stands (melting, no sweeping): its third body stays in the contact.
    const nlohmann::json kept = run("physical_kept");
    const nlohmann::json s = run("physical_swept", effects);
    const double swept = s["swept_elements"], third = s["third_body_count"];
    const double work = s["friction_work_J"], heat = s["friction_heat_J"];
    std::printf("swept %g of %g third-body elements (%.4g mm3 worn; kept in the contact: %g, "
                "%.4g mm3); friction work %.6g J against %.6g kept; balance %.3g\n",
                swept, third, s["wear_volume_mm3"].get<double>(),
                kept["third_body_count"].get<double>(), kept["wear_volume_mm3"].get<double>(), work,
                kept["friction_work_J"].get<double>(),
                s["thermal_energy_balance_error"].get<double>());
    EXPECT_FALSE(kept.contains("swept_elements")); // not asked for, not reported
    EXPECT_GT(swept, 0);
    EXPECT_LE(swept, third);
    EXPECT_NEAR(heat + s["friction_heat_dropped_J"].get<double>(), 0.52 * work, 1e-6 * work);
    EXPECT_LT(s["thermal_energy_balance_error"].get<double>(), 1e-4);
}
