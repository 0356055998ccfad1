// The bridge between the coupled continuous mode and the paper's two-zone mode
// (issue 6): on the same 75 um cap, continuous mode (E(T), a sigma_f(T) table that
// steps at 200 C, a heat input fitted so the 200 C isotherm reaches the paper's
// height) against two-zone mode; and WFA against SG in continuous mode.
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
nlohmann::json run_case(const std::string& name) {
    const fs::path out = temp_dir("bridge_" + name);
    const auto r = run_abrade("run " + (source_dir() / "cases/paper" / (name + ".toml")).string() +
                              " -q -o " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return nlohmann::json::parse(read_file(out / "summary.json"));
}
} // namespace

// One test, so each of the four cases runs once.
TEST(Bridge, ContinuousAgainstTwoZoneAndWfaAgainstSg) {
    std::map<std::string, double> continuous;
    for (const std::string grain : {"wfa", "sg"}) {
        const auto cont = run_case(grain + "_bridge");
        const auto zones = run_case(grain + "_bridge_two_zone");
        const double vc = cont["wear_volume_mm3"], vz = zones["wear_volume_mm3"];
        std::printf("%s: continuous %.3e mm3 (isotherm %.1f um, peak %.0f C, first wear %.3f ms), "
                    "two-zone %.3e mm3 (first wear %.3f ms): %+.1f %%\n",
                    grain.c_str(), vc, cont["isotherm_200C_height_um"].get<double>(),
                    cont["peak_temperature_C"].get<double>(),
                    cont["wear_onset_ms"].is_null() ? -1.0 : cont["wear_onset_ms"].get<double>(),
                    vz,
                    zones["wear_onset_ms"].is_null() ? -1.0 : zones["wear_onset_ms"].get<double>(),
                    100 * (vc - vz) / vz);
        EXPECT_NEAR(vc, vz, 0.25 * vz) << grain;
        continuous[grain] = vc;
    }
    EXPECT_GT(continuous["wfa"], continuous["sg"]) << "WFA wears more than SG in continuous mode";
}
