// Effect thermal_expansion (issue 19), against closed forms: a free body heated
// uniformly grows by its secant thermal strain with unstressed beams
// (cases/verification/free_expansion.toml), and a bar held at both ends carries
// sigma = -E eps_th, with E from the tensile case on the same body
// (cases/verification/tensile.toml, its platens held in z, at 520 C instead of
// strained).
#include "core/case_file.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace abrade;
using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
// The secant thermal strain the case's table gives at t_c (degC), by linear
// interpolation of alpha_s between the table's points.
double secant_strain(const core::CaseFile& c, double t_c) {
    const auto t = c.reals("material.expansion_temperatures");
    const auto a = c.reals("material.expansion_coefficients");
    double alpha = a.front();
    if (t_c >= t.back()) alpha = a.back();
    for (size_t k = 1; k < t.size(); ++k)
        if (t_c >= t[k - 1] && t_c <= t[k])
            alpha = a[k - 1] + (a[k] - a[k - 1]) * (t_c - t[k - 1]) / (t[k] - t[k - 1]);
    return alpha * (t_c - c.real("material.expansion_reference"));
}
} // namespace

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
    const double e = -csv_last(pulled / "series.csv", "top.force_z_sum") / area /
                     csv_last(pulled / "series.csv", "middle.strain_zz");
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
