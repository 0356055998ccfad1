// The paper's 2D thermal model (section 3) run in the DEM, against the paper's
// isotherm heights and against an independent continuum solution of the same plane
// 2D problem (fd2d_reference.hpp), computed here on a 1 um grid.
#include "tests/test_util.hpp"
#include "tests/validation/fd2d_reference.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace abrade;
using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
struct Case {
    const char* name;
    double q;          ///< W/m2
    double paper_iso;  ///< um
    double paper_peak; ///< C
};

void compare(const Case& c) {
    const fs::path out = temp_dir(c.name);
    const auto r = run_abrade("run " + (source_dir() / "cases/paper" / c.name).string() +
                              ".toml -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
    const double iso = s["isotherm_200C_height_um"], peak = s["peak_temperature_C"];
    const thermal::PropertyTable k({293.15, 473.15, 923.15}, {37, 20, 9});
    const thermal::PropertyTable cp({293.15, 473.15, 923.15}, {780, 1046, 1225});
    const Fd2dResult fd = fd2d_disk(175e-6, 17.5e-6, c.q, 1e4, 0.85e-3, 1e-6, k, cp, 3900.0);
    std::printf("%s: DEM (%d elements) isotherm %.1f um, peak %.0f C | continuum (1 um grid) "
                "isotherm %.1f um, peak %.0f C (surface %.0f C) | paper %.0f um, ~%.0f C\n",
                c.name, s["n_elements"].get<int>(), iso, peak, fd.isotherm_um, fd.peak_C,
                fd.surface_peak_C, c.paper_iso, c.paper_peak);
    std::printf("  isotherm: DEM vs continuum %+.1f %%, DEM vs paper %+.1f %%, continuum vs "
                "paper %+.1f %%; peak: DEM vs continuum surface %+.1f %%\n",
                100 * (iso - fd.isotherm_um) / fd.isotherm_um,
                100 * (iso - c.paper_iso) / c.paper_iso,
                100 * (fd.isotherm_um - c.paper_iso) / c.paper_iso,
                100 * (peak - fd.surface_peak_C) / fd.surface_peak_C);
    // Like with like: the DEM against the continuum solution of the same problem.
    EXPECT_NEAR(iso, fd.isotherm_um, 0.10 * fd.isotherm_um);
    // Energy: what came in is what is stored or convected away (convection is small).
    EXPECT_NEAR(s["enthalpy_J"].get<double>(), s["energy_in_J"].get<double>(),
                0.01 * s["energy_in_J"].get<double>());
}
} // namespace

TEST(PaperThermal2D, WfaAt30ms) {
    compare({"thermal2d_wfa", 384.3e6, 38.0, 600.0});
}
TEST(PaperThermal2D, SgAt30ms) {
    compare({"thermal2d_sg", 483.4e6, 47.0, 720.0});
}
