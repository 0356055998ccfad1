// Only what the scene calls for: a thermal-only case publishes (so allocates) no
// mechanics field and builds no contact search; a mechanics-only case carries no
// temperature.
#include "tests/cli/small_coupled_case.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
const char* kBody = "[body]\nshape = \"cap\"\ndiameter = \"100 um\"\ntop_radius = \"40 um\"\n"
                    "element_radius = \"3 um\"\n";
nlohmann::json run_text(const std::string& name, const std::string& text, std::string* vtp) {
    const fs::path dir = temp_dir(name);
    write_file(dir / "case.toml", text);
    const auto r =
        run_abrade("run " + (dir / "case.toml").string() + " -q -o " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    *vtp = read_file(dir / "out/vtk/elements_000001.vtp");
    return nlohmann::json::parse(read_file(dir / "out/summary.json"));
}
} // namespace

TEST(SceneEffects, ThermalOnlyHasNoMechanics) {
    std::string vtp;
    const auto s = run_text("thermal_only",
                            std::string(kBody) +
                                "[effects]\nlist = [\"conduction\", \"flux\"]\n[thermal]\nflux = "
                                "1e8\nflux_region = \"patch\"\n[run]\nt_end = 1e-4\n"
                                "output_interval = 5e-5\n",
                            &vtp);
    EXPECT_NE(vtp.find("temperature [K]"), std::string::npos);
    EXPECT_EQ(vtp.find("velocity"), std::string::npos);
    EXPECT_FALSE(s.contains("contact_rebuilds"));
    EXPECT_FALSE(s.contains("broken_beams"));
    EXPECT_TRUE(s.contains("peak_temperature_C"));
}

TEST(SceneEffects, MechanicsOnlyHasNoTemperature) {
    std::string vtp;
    const auto s =
        run_text("mechanics_only",
                 std::string(kBody) + "[effects]\nlist = [\"beams\", \"plane_contact\", \"load\"]\n"
                                      "[run]\nt_end = 2e-5\noutput_interval = 1e-5\n",
                 &vtp);
    EXPECT_NE(vtp.find("velocity [m/s]"), std::string::npos);
    EXPECT_EQ(vtp.find("temperature"), std::string::npos);
    EXPECT_FALSE(s.contains("peak_temperature_C"));
    EXPECT_FALSE(s.contains("cvode"));
    EXPECT_EQ(s["contact_rebuilds"].get<int>(), 0); // no pair_contact: no neighbour search
}

// Contact conduction is an effect: asked for, heat crosses the contacts that no
// intact beam joins (reported), the heat balance still holds; not asked, nothing.
TEST(SceneEffects, ContactConductionOnlyWhenAsked) {
    const auto dir = abrade::test::temp_dir("contact_conduction");
    std::string text = abrade::test::small_coupled_case("contact_conduction");
    abrade::test::write_file(dir / "without.toml", text);
    const std::string effects = "\"temperature_strength\"]";
    text.replace(text.find(effects), effects.size(),
                 "\"temperature_strength\", \"contact_conduction\"]");
    abrade::test::write_file(dir / "with.toml", text);
    for (const char* name : {"with", "without"}) {
        const auto r =
            abrade::test::run_abrade("run " + (dir / (std::string(name) + ".toml")).string() +
                                     " -q -o " + (dir / name).string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const auto with = nlohmann::json::parse(abrade::test::read_file(dir / "with/summary.json"));
    const auto without =
        nlohmann::json::parse(abrade::test::read_file(dir / "without/summary.json"));
    EXPECT_GT(with["conducting_contacts_max"].get<int>(), 0);
    EXPECT_FALSE(without.contains("conducting_contacts_max"));
    EXPECT_LT(with["thermal_energy_balance_error"].get<double>(), 1e-3);
}
