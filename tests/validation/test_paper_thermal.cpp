// The paper's 2D thermal model (section 3) run in the DEM, against the paper's
// isotherm heights and against an independent continuum solution of the same plane
// 2D problem (fd2d_reference.hpp), computed here on a 1 um grid.
//
// The DEM's peak is the hottest element, and which element that is depends on the
// packing (a heated surface element with two or three beams runs 10-20 % hotter than
// its neighbours). So each case runs on three packings (seeds 1-3 of the same
// body) and the peak is compared as their mean; each packing's figure is printed.
#include "tests/test_util.hpp"
#include "tests/validation/fd2d_reference.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

using namespace abrade;
using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
struct Case {
    const char* name;
    double q;          ///< W/m2
    double t_end;      ///< s
    double paper_iso;  ///< um
    double paper_peak; ///< C
    bool paper_speed;  ///< the speed the paper's isotherm heights come from (25 m/s)
};

constexpr int kPackings = 3;

void compare(const Case& c) {
    double iso = 0.0, peak = 0.0, iso_lo = 1e9, iso_hi = 0.0, peak_lo = 1e9, peak_hi = 0.0;
    int elements = 0;
    for (int seed = 1; seed <= kPackings; ++seed) {
        const fs::path out = temp_dir(std::string(c.name) + "_seed" + std::to_string(seed));
        // Seed 1 is the case's own body file; the others have files of their own.
        const std::string body = seed == 1 ? ""
                                           : " --set body.seed=" + std::to_string(seed) +
                                                 " --set body.file=thermal2d_body_seed" +
                                                 std::to_string(seed) + ".h5";
        const auto r = run_abrade("run " + (source_dir() / "cases/paper" / c.name).string() +
                                  ".toml -q -o " + out.string() + body);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const auto s = nlohmann::json::parse(read_file(out / "summary.json"));
        const double i = s["isotherm_200C_height_um"], p = s["peak_temperature_C"];
        std::printf("%s, packing %d: isotherm %.1f um, peak %.0f C\n", c.name, seed, i, p);
        iso += i / kPackings;
        peak += p / kPackings;
        iso_lo = std::min(iso_lo, i), iso_hi = std::max(iso_hi, i);
        peak_lo = std::min(peak_lo, p), peak_hi = std::max(peak_hi, p);
        elements = s["n_elements"].get<int>();
        // Energy: what came in is what is stored or convected away (convection is small).
        EXPECT_NEAR(s["enthalpy_J"].get<double>(), s["energy_in_J"].get<double>(),
                    0.01 * s["energy_in_J"].get<double>());
    }
    const thermal::PropertyTable k({293.15, 473.15, 923.15}, {37, 20, 9});
    const thermal::PropertyTable cp({293.15, 473.15, 923.15}, {780, 1046, 1225});
    const Fd2dResult fd = fd2d_disk(175e-6, 17.5e-6, c.q, 1e4, c.t_end, 1e-6, k, cp, 3900.0);
    const double cs = fd.surface_peak_C;
    std::printf("%s: DEM (%d elements, mean of %d packings) isotherm %.1f um (%.1f-%.1f), peak "
                "%.0f C (%.0f-%.0f) | continuum (1 um grid) isotherm %.1f um, peak %.0f C "
                "(surface %.0f C) | paper %.0f um, ~%.0f C\n",
                c.name, elements, kPackings, iso, iso_lo, iso_hi, peak, peak_lo, peak_hi,
                fd.isotherm_um, fd.peak_C, cs, c.paper_iso, c.paper_peak);
    std::printf("  isotherm: DEM vs continuum %+.1f %%, DEM vs paper %+.1f %%, continuum vs "
                "paper %+.1f %%; peak: DEM vs continuum surface %+.1f %% (packings %+.1f to "
                "%+.1f %%)\n",
                100 * (iso - fd.isotherm_um) / fd.isotherm_um,
                100 * (iso - c.paper_iso) / c.paper_iso,
                100 * (fd.isotherm_um - c.paper_iso) / c.paper_iso, 100 * (peak - cs) / cs,
                100 * (peak_lo - cs) / cs, 100 * (peak_hi - cs) / cs);
    // Like with like: the DEM against the continuum solution of the same problem.
    EXPECT_NEAR(iso, fd.isotherm_um, 0.10 * fd.isotherm_um);
    EXPECT_NEAR(peak, cs, 0.10 * cs);
    // Against the paper, at the speed its isotherm heights belong to (README).
    if (c.paper_speed) {
        EXPECT_NEAR(iso, c.paper_iso, 0.10 * c.paper_iso);
    }
}
} // namespace

// The cases: 30 m/s, contact time 0.85 ms (Table 3).
TEST(PaperThermal2D, WfaAt30ms) {
    compare({"thermal2d_wfa", 384.3e6, 0.85e-3, 38.0, 600.0, false});
}
TEST(PaperThermal2D, SgAt30ms) {
    compare({"thermal2d_sg", 483.4e6, 0.85e-3, 47.0, 720.0, false});
}
// 25 m/s, 0.92 ms: the continuum solution gives the paper's 38 / 47 um here.
TEST(PaperThermal2D, WfaAt25ms) {
    compare({"thermal2d_wfa_25ms", 337.7e6, 0.92e-3, 38.0, 600.0, true});
}
TEST(PaperThermal2D, SgAt25ms) {
    compare({"thermal2d_sg_25ms", 413.9e6, 0.92e-3, 47.0, 720.0, true});
}
