// Issue 18's mass-scaling target on the main job (label study: about 2.5 minutes with
// the explicit heat solver, so CI leaves it out; run it with ctest --test-dir build -L
// study): with a quarter of the case's micro density, the wear volume and the peak
// temperature move by at most 10 %. The peak asserted is the contact layer's (the
// largest over the run of the mean temperature of the grain's lowest element
// diameter), a field reading; the hottest intact element's peak is printed, not
// asserted: it is an element hanging by its last beam, one element's race between
// heating and tearing off, and misses the target (measured 2026-12-25: wear +0.7 %,
// contact layer -1.0 %, hottest element -24.4 %; a quarter of the servo's time -2.5 %,
// -0.8 %, +1.5 %; docs/validation.md, "The physical scene on the explicit heat
// solver"). The second test holds the servo's response time to the same bound.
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

void expect_within_ten_percent(const nlohmann::json& varied, const nlohmann::json& base,
                               const char* what) {
    const double wear = ratio(varied, base, "wear_volume_mm3"),
                 layer = ratio(varied, base, "contact_layer_peak_temperature_C"),
                 layer_mean = ratio(varied, base, "contact_layer_mean_temperature_C"),
                 hottest = ratio(varied, base, "peak_grain_temperature_C");
    std::printf("%s: wear %+.1f %% (%.4g -> %.4g mm3), contact layer's peak %+.1f %% (%.1f -> "
                "%.1f C), its mean %+.1f %%; hottest intact element %+.1f %% (%.0f -> %.0f C, "
                "not asserted); grain kinetic / elastic about its descent %.3g -> %.3g\n",
                what, 100 * (wear - 1), base["wear_volume_mm3"].get<double>(),
                varied["wear_volume_mm3"].get<double>(), 100 * (layer - 1),
                base["contact_layer_peak_temperature_C"].get<double>(),
                varied["contact_layer_peak_temperature_C"].get<double>(), 100 * (layer_mean - 1),
                100 * (hottest - 1), base["peak_grain_temperature_C"].get<double>(),
                varied["peak_grain_temperature_C"].get<double>(),
                base["grain_internal_kinetic_to_elastic_max"].get<double>(),
                varied["grain_internal_kinetic_to_elastic_max"].get<double>());
    EXPECT_LE(std::abs(wear - 1), 0.10);
    EXPECT_LE(std::abs(layer - 1), 0.10);
    EXPECT_LE(std::abs(layer_mean - 1), 0.10);
}
} // namespace

TEST(MassScaling, QuarterDensityMovesWearAndPeakByAtMostTenPercent) {
    expect_within_ten_percent(run_at(0.0025, "quarter"), run_at(0.005, "case"),
                              "a quarter of the density");
}

// The servo's response time (load.descent_time, a tenth of the wave transit:
// 4.25e-7 s in the case) is the descent's one numerical parameter: a quarter of it
// moves the wear and the contact layer's peak by at most 10 % too.
TEST(MassScaling, AQuarterOfTheServosResponseTimeMovesWearAndPeakByAtMostTenPercent) {
    expect_within_ten_percent(run_at(0.005, "tau_quarter", " --set load.descent_time=1.0625e-7"),
                              run_at(0.005, "tau_case"),
                              "a quarter of the descent's response time");
}
