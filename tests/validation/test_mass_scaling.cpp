// Issue 18's mass-scaling target on the main job (label study: about 9 minutes on one
// thread, so CI leaves it out; run it with ctest --test-dir build -L study): with a
// quarter of the case's micro density, the wear volume and the peak temperature of
// the intact grain move by at most 10 %. Measured with the servo's descent and the
// loaded cut held: the wear by +2.1 %, the peak by +0.7 % (docs/validation.md). The
// second holds the servo's response time to the same bound (-3.3 %, +0.15 %).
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
// The varied run's figure over the case's.
double ratio(const nlohmann::json& light, const nlohmann::json& base, const char* key) {
    return light[key].get<double>() / base[key].get<double>();
}
} // namespace

TEST(MassScaling, QuarterDensityMovesWearAndPeakByAtMostTenPercent) {
    const auto base = run_at(0.005, "case"), light = run_at(0.0025, "quarter");
    const double wear = ratio(light, base, "wear_volume_mm3"),
                 peak = ratio(light, base, "peak_grain_temperature_C");
    std::printf("a quarter of the density: wear %+.1f %% (%.4g -> %.4g mm3), peak %+.1f %%, "
                "grain kinetic / elastic %.3g -> %.3g\n",
                100 * (wear - 1), base["wear_volume_mm3"].get<double>(),
                light["wear_volume_mm3"].get<double>(), 100 * (peak - 1),
                base["grain_kinetic_to_elastic_max"].get<double>(),
                light["grain_kinetic_to_elastic_max"].get<double>());
    EXPECT_LE(std::abs(wear - 1), 0.10);
    EXPECT_LE(std::abs(peak - 1), 0.10);
}

// The servo's response time (load.descent_time, a tenth of the wave transit:
// 4.25e-7 s in the case) is the descent's one numerical parameter: a quarter of it
// moves the wear and the peak by at most 10 % too (measured: wear -3.3 %, peak +0.15 %).
TEST(MassScaling, AQuarterOfTheServosResponseTimeMovesWearAndPeakByAtMostTenPercent) {
    const auto base = run_at(0.005, "tau_case"),
               quick = run_at(0.005, "tau_quarter", " --set load.descent_time=1.0625e-7");
    const double wear = ratio(quick, base, "wear_volume_mm3"),
                 peak = ratio(quick, base, "peak_grain_temperature_C");
    std::printf("a quarter of the descent's response time: wear %+.1f %% (%.4g -> %.4g mm3), "
                "peak %+.1f %%\n",
                100 * (wear - 1), base["wear_volume_mm3"].get<double>(),
                quick["wear_volume_mm3"].get<double>(), 100 * (peak - 1));
    EXPECT_LE(std::abs(wear - 1), 0.10);
    EXPECT_LE(std::abs(peak - 1), 0.10);
}
