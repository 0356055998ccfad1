// Issue 18's mass-scaling target on the main job (label study: about 7 minutes on one
// thread, so CI leaves it out; run it with ctest --test-dir build -L study): with a
// quarter of the case's micro density, the wear volume and the peak temperature of
// the intact grain move by at most 10 %. Measured: the peak by about 1 %, the wear by
// about 11 % (docs/validation.md): this test fails until the scene is quasi-static.
// The second runs the same check with the servo's descent (about 6 minutes).
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
nlohmann::json run_at(double wave_fraction, const std::string& tag, const std::string& sets = "") {
    const fs::path file = source_dir() / "cases" / "grain_coupled_wfa.toml";
    const fs::path out = temp_dir("mass_scaling_" + tag);
    const auto r =
        run_abrade("run " + file.string() + " -q --set output.vtk=false -o " + out.string() +
                   " --set micro.wave_fraction=" + std::to_string(wave_fraction) + sets);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return nlohmann::json::parse(read_file(out / "summary.json"));
}
// The lighter run's figure over the case's.
double ratio(const nlohmann::json& light, const nlohmann::json& base, const char* key) {
    return light[key].get<double>() / base[key].get<double>();
}
} // namespace

TEST(MassScaling, QuarterDensityMovesWearAndPeakByAtMostTenPercent) {
    const auto base = run_at(0.005, "case"), light = run_at(0.0025, "quarter");
    const double wear = ratio(light, base, "wear_volume_mm3"),
                 peak = ratio(light, base, "peak_grain_temperature_C");
    std::printf("a quarter of the density: wear %+.1f %%, peak %+.1f %%, grain kinetic / elastic "
                "%.3g -> %.3g\n",
                100 * (wear - 1), 100 * (peak - 1),
                base["grain_kinetic_to_elastic_max"].get<double>(),
                light["grain_kinetic_to_elastic_max"].get<double>());
    EXPECT_LE(std::abs(wear - 1), 0.10);
    EXPECT_LE(std::abs(peak - 1), 0.10);
}

// The same check with the descent held by effect servo_descent, damped about it, and
// its response time in seconds (4.25e-7 s, a tenth of the case's wave transit): the
// density then leaves the answer (measured: wear -2.5 %, peak +0.9 %), though the
// answer still follows that response time (docs/validation.md).
TEST(MassScaling, WithTheServoAtAFixedResponseTimeAQuarterDensityHoldsTheWear) {
    const std::string sets =
        " --set 'effects.list=[\"beams\", \"failure\", \"plane_contact\", \"friction\", "
        "\"pair_contact\", \"adhesion\", \"load\", \"servo_descent\", \"settling\", "
        "\"conduction\", \"convection\", \"contact_conduction\", \"friction_heating\", "
        "\"melting\", \"temperature_stiffness\", \"temperature_strength\"]' "
        "--set damping.local=0.7 --set load.descent_time=4.25e-7";
    const auto base = run_at(0.005, "servo_case", sets),
               light = run_at(0.0025, "servo_quarter", sets);
    const double wear = ratio(light, base, "wear_volume_mm3"),
                 peak = ratio(light, base, "peak_grain_temperature_C");
    std::printf("servo, a quarter of the density: wear %+.1f %% (%.4g -> %.4g mm3), peak %+.1f "
                "%%, grain kinetic / elastic about its mean %.3g -> %.3g\n",
                100 * (wear - 1), base["wear_volume_mm3"].get<double>(),
                light["wear_volume_mm3"].get<double>(), 100 * (peak - 1),
                base["grain_internal_kinetic_to_elastic_max"].get<double>(),
                light["grain_internal_kinetic_to_elastic_max"].get<double>());
    EXPECT_LE(std::abs(wear - 1), 0.10);
    EXPECT_LE(std::abs(peak - 1), 0.10);
}
