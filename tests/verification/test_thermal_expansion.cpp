// Effect thermal_expansion (issue 19), against closed forms: a free body heated
// uniformly grows by its secant thermal strain with unstressed beams
// (cases/verification/free_expansion.toml), and a bar held at both ends carries
// sigma = -E eps_th, with E from the tensile case on the same body
// (cases/verification/tensile.toml, its platens held in z, at 520 C instead of
// strained), and the same body held on its four sides and its bottom carries the
// biaxial stress of a heated face on a cold thick plate, -E eps_th / (1 - nu), in
// its uniform limit. (The transient of a heated face: test_heated_face.cpp.)
#include "core/case_file.hpp"
#include "tests/test_util.hpp"
#include "tests/verification/case_figures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace abrade;
using namespace abrade::test;
namespace fs = std::filesystem;

TEST(ThermalExpansion, FreeBodyGrowsByItsThermalStrainUnstressed) {
    const fs::path file = source_dir() / "cases/verification/free_expansion.toml";
    const fs::path out = temp_dir("free_expansion");
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const core::CaseFile c = core::CaseFile::load(file);
    const double eps = secant_strain(c, c.real("thermal.initial_temperature"));
    const fs::path csv = out / "series.csv";
    const double sigma_scale = 385e9 * eps; // E alpha dT with the macro modulus
    double worst_strain = 0.0;
    for (const char* a : {"xx", "yy", "zz"})
        worst_strain =
            std::max(worst_strain, std::abs(csv_last(csv, std::string("body.strain_") + a) - eps));
    const double worst_stress = std::max(std::abs(csv_last(csv, "body.beam_stress_min_Pa")),
                                         std::abs(csv_last(csv, "body.beam_stress_max_Pa")));
    std::printf("free expansion at %.0f C: eps_th %.6e, strain off by at most %.2e; beam stress "
                "at most %.3g Pa = %.2e of E eps_th\n",
                c.real("thermal.initial_temperature"), eps, worst_strain, worst_stress,
                worst_stress / sigma_scale);
    EXPECT_LT(worst_strain, 1e-6 * eps);
    EXPECT_LT(worst_stress, 1e-6 * sigma_scale);
}

TEST(ThermalExpansion, BarHeldAtBothEndsCarriesEAlphaDT) {
    const fs::path file = source_dir() / "cases/verification/tensile.toml";
    const core::CaseFile c = core::CaseFile::load(file);
    const double area = c.reals("body.size")[0] * c.reals("body.size")[1];
    // E from the tensile case as it is.
    const fs::path pulled = temp_dir("held_bar_tensile");
    auto r = run_abrade("run " + file.string() + " -q -o " + pulled.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const double e = tensile_moduli(pulled / "series.csv", area).youngs_modulus;
    // The same body and platens, unstrained, at 520 C.
    const fs::path heated = temp_dir("held_bar_heated");
    r = run_abrade("run " + file.string() + " -q -o " + heated.string() +
                   " --set 'initial.strain=[0.0, 0.0, 0.0]' --set thermal.initial_temperature=520"
                   " --set 'effects.list=[\"beams\", \"conduction\", \"thermal_expansion\"]'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const double eps = secant_strain(c, 520.0);
    const double sigma = -csv_last(heated / "series.csv", "top.force_z_sum") / area;
    std::printf("held bar at 520 C: sigma %.4g MPa against -E eps_th = %.4g MPa (E %.2f GPa): "
                "%+.2f %%\n",
                sigma / 1e6, -e * eps / 1e6, e / 1e9, 100 * (sigma / (-e * eps) - 1));
    EXPECT_NEAR(sigma, -e * eps, 0.05 * e * eps);
}

TEST(ThermalExpansion, LayerHeldOnItsSidesCarriesTheBiaxialStress) {
    const fs::path file = source_dir() / "cases/verification/tensile.toml";
    const core::CaseFile c = core::CaseFile::load(file);
    const auto size = c.reals("body.size");
    const fs::path pulled = temp_dir("held_layer_tensile");
    auto r = run_abrade("run " + file.string() + " -q -o " + pulled.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto [e, nu] = tensile_moduli(pulled / "series.csv", size[0] * size[1]);
    // The sides held normal to themselves, the bottom in z, the top free, at 520 C:
    // the lateral strain is zero, so sigma_xx = sigma_yy = -E eps_th / (1 - nu).
    const fs::path heated = temp_dir("held_layer_heated");
    const std::string sides =
        " --set 'initial.strain=[0.0, 0.0, 0.0]' --set thermal.initial_temperature=520"
        " --set 'effects.list=[\"beams\", \"conduction\", \"thermal_expansion\"]'"
        " --set set.top_platen.part=x+ --set 'condition.top.axes=[\"x\"]'"
        " --set set.xminus.region=boundary --set set.xminus.part=x-"
        " --set condition.xminus.type=fix --set condition.xminus.set=xminus"
        " --set 'condition.xminus.axes=[\"x\"]'"
        " --set set.yplus.region=boundary --set set.yplus.part=y+"
        " --set condition.yplus.type=fix --set condition.yplus.set=yplus"
        " --set 'condition.yplus.axes=[\"y\"]'"
        " --set set.yminus.region=boundary --set set.yminus.part=y-"
        " --set condition.yminus.type=fix --set condition.yminus.set=yminus"
        " --set 'condition.yminus.axes=[\"y\"]'";
    r = run_abrade("run " + file.string() + " -q -o " + heated.string() + sides);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const double eps = secant_strain(c, 520.0);
    const double sigma = -csv_last(heated / "series.csv", "top.force_x_sum") / (size[1] * size[2]);
    const double expected = -e * eps / (1 - nu);
    std::printf("layer held on its sides at 520 C: sigma_xx %.4g MPa against -E eps_th / (1 - nu) "
                "= %.4g MPa (E %.2f GPa, nu %.4f): %+.2f %%\n",
                sigma / 1e6, expected / 1e6, e / 1e9, nu, 100 * (sigma / expected - 1));
    EXPECT_NEAR(sigma, expected, 0.10 * std::abs(expected));
}

// A steady linear temperature along a free bar (cases/verification/gradient_expansion.toml):
// each slab widens by alpha (T_slab - T_ref) and the bar lengthens by alpha (T_mean -
// T_ref), within 2 %; the beams' mean axial stress is under 1e-3 of E alpha dT, with E
// the case's macro modulus (the extremes, printed, are the network's local swings).
TEST(ThermalExpansion, LinearGradientIsTakenWithoutStress) {
    const fs::path file = source_dir() / "cases/verification/gradient_expansion.toml";
    const fs::path out = temp_dir("gradient_expansion");
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const core::CaseFile c = core::CaseFile::load(file);
    const fs::path csv = out / "series.csv";
    const double alpha = c.reals("material.expansion_coefficients")[0];
    const double t_ref = c.real("material.expansion_reference");
    for (const std::string slab : {"low", "high"}) {
        const double t = csv_last(csv, slab + ".temperature_mean_C");
        for (const char* a : {"xx", "yy"}) {
            const double strain = csv_last(csv, slab + ".strain_" + a);
            std::printf("%s slab at %.1f C: strain_%s %.4e against alpha dT %.4e (%+.2f %%)\n",
                        slab.c_str(), t, a, strain, alpha * (t - t_ref),
                        100 * (strain / (alpha * (t - t_ref)) - 1));
            EXPECT_NEAR(strain, alpha * (t - t_ref), 0.02 * alpha * (t - t_ref)) << slab << a;
        }
    }
    const double t_mean = csv_last(csv, "body.temperature_mean_C");
    const double axial = csv_last(csv, "body.strain_zz");
    EXPECT_NEAR(axial, alpha * (t_mean - t_ref), 0.02 * alpha * (t_mean - t_ref));
    const double scale =
        c.reals("material.youngs_modulus")[0] * alpha *
        (c.real("condition.hot.temperature") - c.real("condition.cold.temperature"));
    const double mean = csv_last(csv, "body.beam_stress_mean_Pa");
    std::printf("gradient: bar strain_zz %.4e against %.4e; beam stress mean %.3g Pa (%.1e of E "
                "alpha dT), extremes %.3g / %.3g Pa\n",
                axial, alpha * (t_mean - t_ref), mean, mean / scale,
                csv_last(csv, "body.beam_stress_min_Pa"), csv_last(csv, "body.beam_stress_max_Pa"));
    EXPECT_LT(std::abs(mean), 1e-3 * scale);
}
