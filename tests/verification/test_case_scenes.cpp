// Scenes written as case files (issue 17): a cantilever clamped at its foot under a
// transverse tip force, against beam theory with E and nu from the virtual tensile
// test on the same body; a sphere whose surface shell is held at another
// temperature, against the series solution of a sphere with a held surface.
#include "core/body_builder.hpp"
#include "core/case_file.hpp"
#include "core/packing.hpp"
#include "core/types.hpp"
#include "mechanics/tensile_calibration.hpp"
#include "tests/test_util.hpp"
#include "tests/verification/case_figures.hpp"
#include "thermal/conduction_calibration.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include <cmath>

using namespace abrade;
using namespace abrade::test;
namespace fs = std::filesystem;

// The virtual tensile test written as a case (cases/verification/tensile.toml) against
// mechanics::virtual_tensile_test on the same sample: E = platen stress over the middle
// half's axial strain, nu = its lateral over its axial strain, both within 0.5 %.
TEST(CaseScenes, TensileCaseAsCalibration) {
    const fs::path file = source_dir() / "cases/verification/tensile.toml";
    const fs::path out = temp_dir("tensile");
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path csv = out / "series.csv";
    const core::CaseFile c = core::CaseFile::load(file);
    const double area = c.reals("body.size")[0] * c.reals("body.size")[1];
    const auto [e, nu] = tensile_moduli(csv, area);

    const core::Body body = core::pack(core::packing_params(c));
    const mechanics::TensileResult t = mechanics::virtual_tensile_test(
        body,
        {c.real("micro.radius_ratio"), c.real("micro.youngs_modulus"), c.real("micro.poisson")});
    std::printf("tensile case: E %.2f GPa, nu %.4f; virtual_tensile_test: E %.2f GPa, nu %.4f "
                "(%+.3f %%, %+.3f %%)\n",
                e / 1e9, nu, t.youngs_modulus / 1e9, t.poisson, 100 * (e / t.youngs_modulus - 1),
                100 * (nu / t.poisson - 1));
    EXPECT_NEAR(e, t.youngs_modulus, 0.005 * t.youngs_modulus);
    EXPECT_NEAR(nu, t.poisson, 0.005 * t.poisson);
}

// `abrade calibrate` driving the tensile case: every trial is a run of the case; the
// targets are reached and the micro values are those the built-in calibration finds on
// the same sample (within 0.5 %).
TEST(CaseScenes, CalibrateDrivesTheTensileCase) {
    const fs::path file = source_dir() / "cases/verification/tensile.toml";
    const fs::path out = temp_dir("calibrate_tensile");
    const auto r = run_abrade("calibrate " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(read_file(out / "calibration.json"));
    const core::CaseFile c = core::CaseFile::load(file);
    const double e = c.real("calibration.youngs_modulus"), nu = c.real("calibration.poisson");
    EXPECT_NEAR(j["reached_youngs_modulus_Pa"].get<double>(), e, 0.005 * e);
    EXPECT_NEAR(j["reached_poisson"].get<double>(), nu, 0.005 * nu);
    const mechanics::Calibration built_in = mechanics::calibrate(
        core::pack(core::packing_params(c)), e, nu,
        {c.real("micro.radius_ratio"), c.real("micro.youngs_modulus"), c.real("micro.poisson")});
    const double r_mu = j["radius_ratio"], e_mu = j["youngs_modulus_Pa"];
    std::printf("calibrated by the case: r_mu %.4f, E_mu %.1f GPa (%d runs); built in: %.4f, "
                "%.1f GPa\n",
                r_mu, e_mu / 1e9, j["tensile_tests"].get<int>(), built_in.section.radius_ratio,
                built_in.section.youngs_modulus / 1e9);
    EXPECT_NEAR(r_mu, built_in.section.radius_ratio, 0.005 * built_in.section.radius_ratio);
    EXPECT_NEAR(e_mu, built_in.section.youngs_modulus, 0.005 * built_in.section.youngs_modulus);
}

// `abrade calibrate` driving the conduction bar (the thin bar of the test above, to a
// conductivity of 30 W/mK): the network is linear in A_th, so the check run reaches it.
TEST(CaseScenes, CalibrateDrivesTheConductionBar) {
    const fs::path file = source_dir() / "cases/verification/heat_bar.toml";
    const fs::path out = temp_dir("calibrate_bar");
    const auto r = run_abrade("calibrate " + file.string() + " -q -o " + out.string() +
                              " --set 'body.size=[42e-6, 42e-6, 150e-6]' --set "
                              "body.element_count=1409 --set calibration.conductivity=30");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(read_file(out / "calibration.json"));
    std::printf("conduction calibration: r_th %.4f -> %.4f, K %.3f -> %.3f W/mK\n",
                j["trial_radius_ratio"].get<double>(), j["thermal_radius_ratio"].get<double>(),
                j["trial_conductivity_W_mK"].get<double>(),
                j["reached_conductivity_W_mK"].get<double>());
    EXPECT_NEAR(j["reached_conductivity_W_mK"].get<double>(), 30.0, 0.005 * 30.0);
    EXPECT_LT(j["thermal_radius_ratio"].get<double>(), j["trial_radius_ratio"].get<double>());
}

// Two workpieces as objects (cases/verification/wedge.toml): a sphere pressed by F
// along -z into a frictionless V-groove of planes tilted by beta = 30 degrees. At
// rest each plane carries F / (2 cos beta).
TEST(CaseScenes, WedgeSplitsTheLoad) {
    const fs::path file = source_dir() / "cases/verification/wedge.toml";
    const fs::path out = temp_dir("wedge");
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(nlohmann::json::parse(read_file(out / "summary.json"))["at_rest"].get<bool>());
    const core::CaseFile c = core::CaseFile::load(file);
    const double f = -c.reals("condition.press.force")[2];
    const double each = f / (2 * c.reals("plane.left.normal")[2]);
    const double left = csv_last(out / "series.csv", "left.normal_force_N");
    const double right = csv_last(out / "series.csv", "right.normal_force_N");
    std::printf("wedge: planes carry %.6g and %.6g N, closed form %.6g N each\n", left, right,
                each);
    EXPECT_NEAR(left, each, 1e-3 * each);
    EXPECT_NEAR(right, each, 1e-3 * each);
}

// A uniform disc source on a large body (cases/verification/disc_source.toml): the
// mean temperature rise of the top-layer elements near the axis against Carslaw and
// Jaeger's on-axis solution, averaged over the same elements' depths, at three times
// once the diffusion length 2 sqrt(alpha t) spans some eight element radii (at 20 us,
// four radii, the model reads +6.6 %: the heat enters the top layer's volume, not a
// surface; docs/validation.md).
TEST(CaseScenes, DiscSourceAgainstCarslawJaeger) {
    const fs::path file = source_dir() / "cases/verification/disc_source.toml";
    const fs::path out = temp_dir("disc_source");
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto time = csv_column(out / "series.csv", "time_s");
    const auto centre = csv_column(out / "series.csv", "centre.temperature_mean_C");
    const core::CaseFile c = core::CaseFile::load(file);
    core::Body body = core::pack(core::packing_params(c));
    core::make_sets(c, body);
    const double top = c.reals("body.size")[2], a = 40e-6, q = c.real("condition.disc_flux.flux");
    const double k = c.reals("material.conductivity")[0];
    const double alpha = k / (c.real("material.density") * c.reals("material.heat_capacity")[0]);
    auto ierfc = [](double x) { return std::exp(-x * x) / std::sqrt(kPi) - x * std::erfc(x); };
    const auto& set = body.sets.get("centre");
    for (const double at : {40e-6, 70e-6, 100e-6}) {
        size_t row = 0;
        while (row + 1 < time.size() && time[row] < at - 1e-9)
            ++row;
        const double l = 2 * std::sqrt(alpha * time[row]);
        double rise = 0.0;
        for (const Index i : set) {
            const double z = top - body.elements.position[i].z();
            rise += q * l / k * (ierfc(z / l) - ierfc(std::sqrt(z * z + a * a) / l));
        }
        rise /= static_cast<double>(set.size());
        const double model = centre[row] - c.real("thermal.initial_temperature");
        std::printf("disc source at %.0f us: rise %.2f K under the centre, Carslaw-Jaeger %.2f K "
                    "(%+.2f %%, %zu elements)\n",
                    1e6 * time[row], model, rise, 100 * (model / rise - 1), set.size());
        EXPECT_NEAR(model, rise, 0.05 * rise) << "t = " << time[row];
    }
}

// The critical-step estimate as a case (cases/verification/critical_step.toml): a free
// strained cube vibrates undamped. At half the estimate its kinetic energy never
// exceeds the energy its beams held at the start (and, shared with the strain, comes
// to about half of it); at three times the estimate the run stops with exit code 3
// and the energy watch's diagnosis.
TEST(CaseScenes, CriticalStepCase) {
    const fs::path file = source_dir() / "cases/verification/critical_step.toml";
    const fs::path stable = temp_dir("critical_stable"), unstable = temp_dir("critical_unstable");
    const auto ok =
        run_abrade("run " + file.string() + " -q --set run.dt_factor=0.5 -o " + stable.string());
    ASSERT_EQ(ok.exit_code, 0) << ok.output;
    const double e0 =
        nlohmann::json::parse(read_file(stable / "summary.json"))["beam_energy_at_start_J"];
    const auto ke = csv_column(stable / "series.csv", "kinetic_energy_J");
    const double top = *std::max_element(ke.begin(), ke.end());
    std::printf("critical step: kinetic energy at most %.3g of the start's %.3g J, %.3g at the "
                "end\n",
                top / e0, e0, ke.back() / e0);
    EXPECT_LT(top, e0);
    EXPECT_GT(ke.back(), 0.2 * e0) << "the cube vibrates";
    const auto bad =
        run_abrade("run " + file.string() + " -q --set run.dt_factor=3 -o " + unstable.string());
    EXPECT_EQ(bad.exit_code, 3) << bad.output;
    EXPECT_NE(bad.output.find("unstable integration"), std::string::npos) << bad.output;
}

// Euler-Bernoulli with Timoshenko's shear term: delta = P L^3 / 3 E I + P L / (kappa G A),
// square section b = h, kappa = 5/6, G = E / 2 (1 + nu). L runs from the top of the
// clamped layer to the loaded tip layer's mean height. E and nu come from the tensile
// case on the same body (cases/verification/cantilever_tension.toml), and so does the
// section's bending rigidity: the axial force each of its ten slabs carries, placed at
// its elements' centres, gives E I_section = sum F_k (x_i - x_c)^2 / strain. Asserted:
// the tip deflection against beam theory with that rigidity (5 %). Printed, not
// asserted: against E I of the box, b h^3 / 12, which a packed section does not reach
// (its outermost forces run through centres about a radius inside the faces; measured
// +5.8 %, docs/validation.md).
TEST(CaseScenes, CantileverDeflection) {
    const fs::path file = source_dir() / "cases/verification/cantilever.toml";
    const fs::path out = temp_dir("cantilever");
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<double> tip = csv_column(out / "series.csv", "tip.displacement_x_mean");
    ASSERT_GE(tip.size(), 3u);
    const double delta = tip.back();
    const double reaction = csv_last(out / "series.csv", "clamp.force_x_sum");

    const fs::path tension_file = source_dir() / "cases/verification/cantilever_tension.toml";
    const fs::path pulled = temp_dir("cantilever_tension");
    const auto rt = run_abrade("run " + tension_file.string() + " -q -o " + pulled.string());
    ASSERT_EQ(rt.exit_code, 0) << rt.output;
    const core::CaseFile c = core::CaseFile::load(file);
    const core::CaseFile ct = core::CaseFile::load(tension_file);
    ASSERT_EQ(c.reals("body.size"), ct.reals("body.size")) << "the tensile case is on another body";
    for (const char* key : {"body.element_count", "body.seed"})
        ASSERT_EQ(c.integer(key), ct.integer(key))
            << key << ": the tensile case is on another body";
    const double b = c.reals("body.size")[0], h = c.reals("body.size")[1];
    const fs::path series = pulled / "series.csv";
    const auto [e, nu] = tensile_moduli(series, b * h);
    const double strain = csv_last(series, "middle.strain_zz");

    core::Body body = core::pack(core::packing_params(ct));
    core::make_sets(ct, body);
    const std::vector<double> share = core::volume_shares(body);
    // Each slab's axial force: its stress times its volume over its length, shared by
    // its elements in proportion to their volumes (as the stress measure's volume is).
    std::vector<std::pair<double, double>> force_at; // (x of an element's centre, force)
    for (int k = 0; k < 10; ++k) {
        const std::string slab = "slab" + std::to_string(k);
        const double length =
            ct.reals("set." + slab + ".max")[2] - ct.reals("set." + slab + ".min")[2];
        const double sigma = csv_last(series, slab + ".stress_zz_Pa");
        for (const Index i : body.sets.get(slab))
            force_at.emplace_back(body.elements.position[i].x(),
                                  sigma * share[static_cast<size_t>(i)] / length);
    }
    double f_sum = 0.0, moment = 0.0;
    for (const auto& [x, f] : force_at) {
        f_sum += f;
        moment += f * x;
    }
    const double x_c = moment / f_sum;
    double ei_section = 0.0;
    for (const auto& [x, f] : force_at)
        ei_section += f * (x - x_c) * (x - x_c) / strain;

    double tip_z = 0.0;
    int tip_n = 0;
    for (Index i = 0; i < body.elements.size(); ++i)
        if (body.elements.position[i].z() >= c.reals("set.tip.point")[2]) {
            tip_z += body.elements.position[i].z();
            ++tip_n;
        }
    const double p = c.reals("condition.tip_load.force")[0];
    const double length = tip_z / tip_n - c.reals("set.clamp.max")[2];
    const double g = e / (2 * (1 + nu));
    const double ei_box = e * b * h * h * h / 12.0, area = b * h;
    const double bending = p * std::pow(length, 3) / 3.0;
    const double shear = p * length / (5.0 / 6.0 * g * area);
    const double box = bending / ei_box + shear, section = bending / ei_section + shear;
    std::printf("cantilever: E %.1f GPa, nu %.3f, L %.2f um; slabs carry %.4f of the platen's "
                "force; E I_section / E I_box %.4f\n",
                e / 1e9, nu, length * 1e6, f_sum / -csv_last(series, "top.force_z_sum"),
                ei_section / ei_box);
    std::printf("cantilever: deflection %.4g m against %.4g with E I_section (%+.2f %%) and "
                "%.4g with E I_box (%+.2f %%; shear term %.3g); reaction %.4g N of %.4g\n",
                delta, section, 100 * (delta / section - 1), box, 100 * (delta / box - 1), shear,
                reaction, p);
    EXPECT_NEAR(reaction, p, 1e-3 * p) << "the clamp carries the load at rest";
    EXPECT_NEAR(tip[tip.size() - 3], delta, 1e-3 * delta) << "the tip is at rest";
    EXPECT_NEAR(f_sum, -csv_last(series, "top.force_z_sum"),
                0.02 * -csv_last(series, "top.force_z_sum"))
        << "the slabs carry the platen's force";
    EXPECT_NEAR(delta, section, 0.05 * section) << "beam theory with the section's rigidity";
}

// A sphere at T0 whose surface shell is held at Ts from t = 0 follows
// theta = (T - Ts) / (T0 - Ts) = 2 sum_n (-1)^(n+1) a / (n pi r) sin(n pi r / a)
// exp(-n^2 pi^2 alpha t / a^2), alpha = K / (rho c_p) (constant properties), with a the
// effective radius: the mean distance of the held elements' centres from the
// sphere's centre. The centre set's mean is compared with the series averaged over
// the same elements.
TEST(CaseScenes, SphereWithHeldSurfaceAgainstSeries) {
    const fs::path file = source_dir() / "cases/verification/held_sphere.toml";
    const fs::path out = temp_dir("held_sphere");
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto time = csv_column(out / "series.csv", "time_s");
    const auto centre = csv_column(out / "series.csv", "centre.temperature_mean_C");
    const auto shell = csv_column(out / "series.csv", "shell.temperature_min_C");

    const core::CaseFile c = core::CaseFile::load(file);
    core::Body body = core::pack(core::packing_params(c));
    core::make_sets(c, body);
    const Vec3 o(0, 0, 0.5 * c.real("body.diameter"));
    double a = 0.0;
    for (const Index i : body.sets.get("shell"))
        a += (body.elements.position[i] - o).norm();
    a /= static_cast<double>(body.sets.get("shell").size());
    const double alpha = c.reals("material.conductivity")[0] /
                         (c.real("material.density") * c.reals("material.heat_capacity")[0]);
    const double t0 = c.real("thermal.initial_temperature");
    const double ts = c.real("condition.hot_surface.temperature");
    std::vector<double> radii;
    for (const Index i : body.sets.get("centre"))
        radii.push_back(std::max((body.elements.position[i] - o).norm(), 1e-12));
    double worst = 0.0;
    for (size_t k = 1; k < time.size(); ++k) {
        double theta = 0.0;
        for (const double rr : radii)
            for (int n = 1; n < 200; ++n) {
                const double x = n * kPi * rr / a;
                theta += 2.0 * (n % 2 ? 1.0 : -1.0) * std::sin(x) / x *
                         std::exp(-n * n * kPi * kPi * alpha * time[k] / (a * a)) /
                         static_cast<double>(radii.size());
            }
        const double err = (centre[k] - (ts + theta * (t0 - ts))) / (ts - t0);
        worst = std::max(worst, std::abs(err));
        std::printf("t %.3g s: centre %.2f C, series %.2f C (%+.2f %% of the step)\n", time[k],
                    centre[k], ts + theta * (t0 - ts), 100 * err);
        EXPECT_NEAR(shell[k], ts, 1e-9) << "the shell is held";
    }
    std::printf("held sphere: a_eff %.2f um of %.1f, worst %.2f %% of Ts - T0\n", a * 1e6,
                0.5e6 * c.real("body.diameter"), 100 * worst);
    EXPECT_LT(worst, 0.02);
}

// The conduction calibration's bar written as a case: its conductivity within 0.5 %
// of the virtual conduction test on the same bar. The case is the calibration's bulk
// bar (7,989 elements, 0.000 % measured, docs/validation.md: 100 s each way); the
// test runs a thinner bar of the same length (1,409 elements), the same check.
TEST(CaseScenes, HeatBarReproducesTheConductionTest) {
    const fs::path file = source_dir() / "cases/verification/heat_bar.toml";
    const fs::path out = temp_dir("heat_bar");
    const std::string thin =
        " --set 'body.size=[42e-6, 42e-6, 150e-6]' --set body.element_count=1409";
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string() + thin);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const double q = csv_last(out / "series.csv", "cold_face.heat_flow");
    const double gradient = csv_last(out / "series.csv", "middle.temperature_gradient_z");
    const core::CaseFile c =
        core::CaseFile::load(file, {"body.size=[42e-6, 42e-6, 150e-6]", "body.element_count=1409"});
    const auto size = c.reals("body.size");
    const double k_case = q / (size[0] * size[1] * -gradient);

    const core::Body bar = core::pack(core::packing_params(c));
    thermal::Material m;
    m.conductivity = thermal::PropertyTable({293.15}, {c.reals("material.conductivity")[0]});
    m.heat_capacity = thermal::PropertyTable({293.15}, {c.reals("material.heat_capacity")[0]});
    m.density = c.real("material.density");
    const double k_test =
        thermal::virtual_conduction_test(bar, m, c.real("thermal.radius_ratio")).conductivity;
    std::printf("heat bar: K %.3f W/mK from the case, %.3f from the conduction test (%+.3f %%)\n",
                k_case, k_test, 100 * (k_case / k_test - 1));
    EXPECT_NEAR(k_case, k_test, 0.005 * k_test);
}
