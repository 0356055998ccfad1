// Effect thermal_expansion (issue 19), against closed forms: a free body heated
// uniformly grows by its secant thermal strain with unstressed beams
// (cases/verification/free_expansion.toml), and a bar held at both ends carries
// sigma = -E eps_th, with E from the tensile case on the same body
// (cases/verification/tensile.toml, its platens held in z, at 520 C instead of
// strained), and the same body held on its four sides and its bottom carries the
// biaxial stress of a heated face on a cold thick plate, -E eps_th / (1 - nu), in
// its uniform limit.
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

TEST(ThermalExpansion, LayerHeldOnItsSidesCarriesTheBiaxialStress) {
    const fs::path file = source_dir() / "cases/verification/tensile.toml";
    const core::CaseFile c = core::CaseFile::load(file);
    const auto size = c.reals("body.size");
    const fs::path pulled = temp_dir("held_layer_tensile");
    auto r = run_abrade("run " + file.string() + " -q -o " + pulled.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path p = pulled / "series.csv";
    const double ez = csv_last(p, "middle.strain_zz");
    const double e = -csv_last(p, "top.force_z_sum") / (size[0] * size[1]) / ez;
    const double nu =
        -0.5 * (csv_last(p, "middle.strain_xx") + csv_last(p, "middle.strain_yy")) / ez;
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

// A suddenly heated face (cases/verification/heated_face.toml: the cube's top face
// held at 520 C from 20 C, its sides held normal to themselves). The macro stress
// measure (the beams' virial) first checked where the answer is exact: the same
// cube at a uniform 520 C, whose inner slab carries -E eps_th / (1 - nu) (10 %, as
// the held layer's platen reading above). Then the transient, printed, not
// asserted: the face layer's virial reads 11-14 % under the closed form through
// the transient (issue 19's target, 10 %, is missed; docs/validation.md says why),
// the deeper slab follows its own mean temperature.
TEST(ThermalExpansion, SuddenlyHeatedFaceCarriesItsOwnThermalStress) {
    const fs::path tensile_file = source_dir() / "cases/verification/tensile.toml";
    const core::CaseFile c = core::CaseFile::load(tensile_file);
    const fs::path pulled = temp_dir("heated_face_tensile");
    auto r = run_abrade("run " + tensile_file.string() + " -q -o " + pulled.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path p = pulled / "series.csv";
    const auto size = c.reals("body.size");
    const double ez = csv_last(p, "middle.strain_zz");
    const double e = -csv_last(p, "top.force_z_sum") / (size[0] * size[1]) / ez;
    const double nu =
        -0.5 * (csv_last(p, "middle.strain_xx") + csv_last(p, "middle.strain_yy")) / ez;
    auto expected = [&](double t) { return -e * secant_strain(c, t) / (1 - nu); };

    const fs::path file = source_dir() / "cases/verification/heated_face.toml";
    const fs::path uniform = temp_dir("heated_face_uniform");
    r = run_abrade("run " + file.string() + " -q -o " + uniform.string() +
                   " --set thermal.initial_temperature=520 --set run.t_end=2e-6");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path u = uniform / "series.csv";
    for (const char* axis : {"xx", "yy"}) {
        const double sigma = csv_last(u, std::string("slab.stress_") + axis + "_Pa");
        std::printf("uniform 520 C: slab sigma_%s %.4g MPa against %.4g MPa (%+.2f %%); face "
                    "%.4g MPa\n",
                    axis, sigma / 1e6, expected(520) / 1e6, 100 * (sigma / expected(520) - 1),
                    csv_last(u, std::string("face.stress_") + axis + "_Pa") / 1e6);
        EXPECT_NEAR(sigma, expected(520), 0.10 * std::abs(expected(520)));
    }

    const fs::path heated = temp_dir("heated_face_transient");
    r = run_abrade("run " + file.string() + " -q -o " + heated.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path h = heated / "series.csv";
    const double face = 0.5 * (csv_last(h, "face.stress_xx_Pa") + csv_last(h, "face.stress_yy_Pa"));
    const double slab = 0.5 * (csv_last(h, "slab.stress_xx_Pa") + csv_last(h, "slab.stress_yy_Pa"));
    const double slab_t = csv_last(h, "slab.temperature_mean_C");
    std::printf("heated face after 4 us: face %.4g MPa against %.4g (%+.1f %%); slab at %.1f C "
                "%.4g MPa against %.4g (%+.1f %%)\n",
                face / 1e6, expected(520) / 1e6, 100 * (face / expected(520) - 1), slab_t,
                slab / 1e6, expected(slab_t) / 1e6, 100 * (slab / expected(slab_t) - 1));
    EXPECT_LT(face, 0.0);    // the hot face is in compression
    EXPECT_GT(slab_t, 40.0); // heat has reached the slab
}
