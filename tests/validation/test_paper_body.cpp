// The paper's bodies (MODEL.md section 1): the half sphere of 41,671 elements and
// its bottom zone up to a pressure surface of radius 106 um (5,448 in the paper).
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
nlohmann::json run_case(const std::string& name, const std::string& extra = "") {
    const fs::path out = temp_dir("paper_" + name);
    const auto r = run_abrade("run " + (source_dir() / "cases/paper" / (name + ".toml")).string() +
                              " -q -o " + out.string() + " " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    auto s = nlohmann::json::parse(read_file(out / "summary.json"));
    s["_dir"] = out.string();
    return s;
}
} // namespace

TEST(PaperBody, HalfSphereOf41671Elements) {
    const auto s = run_case("half_sphere_body");
    const int n = s["n_elements"];
    std::printf("half sphere: %d elements (paper 41,671), mean radius %.3f um, fraction %.4f "
                "(net of overlaps %.4f), coordination %.2f, max overlap %.3f, packed in %.1f s\n",
                n, 1e6 * s["mean_radius_m"].get<double>(), s["packing_fraction"].get<double>(),
                s["packing_fraction_net"].get<double>(), s["mean_coordination"].get<double>(),
                s["max_overlap"].get<double>(), s["packing_wall_s"].get<double>());
    EXPECT_NEAR(n, 41671, 0.01 * 41671);
    EXPECT_GE(s["packing_fraction_net"].get<double>(), 0.63);
    EXPECT_LT(s["max_overlap"].get<double>(), 0.1);
    EXPECT_LT(s["packing_residual_force"].get<double>(), 1e-3);

    // ParaView-readable: VTK's reader gets every element and beam back.
    const fs::path vtk = fs::path(s["_dir"].get<std::string>()) / "vtk";
    vtkNew<vtkXMLPolyDataReader> e, b;
    e->SetFileName((vtk / "elements_000000.vtp").c_str());
    e->Update();
    EXPECT_EQ(e->GetOutput()->GetNumberOfPoints(), n);
    b->SetFileName((vtk / "beams_000000.vtp").c_str());
    b->Update();
    EXPECT_EQ(b->GetOutput()->GetNumberOfLines(), s["n_beams"].get<int>());
}

TEST(PaperBody, BottomZoneUpToPressureRadius106um) {
    const auto s = run_case("bottom_zone_body");
    const int n = s["n_elements"];
    std::printf("bottom zone: %d elements (paper 5,448): %+.1f %%\n", n,
                100.0 * (n - 5448) / 5448.0);
    EXPECT_NEAR(n, 5448, 0.15 * 5448);
    EXPECT_GE(s["packing_fraction_net"].get<double>(), 0.63);
}
