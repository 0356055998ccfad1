// The paper's bodies (MODEL.md section 1): the half sphere of 41,671 elements and
// its bottom zone up to a pressure surface of radius 106 um (5,448 in the paper).
#include "core/body_builder.hpp"
#include "core/case_file.hpp"
#include "tests/test_util.hpp"
#include "viz/body_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstring>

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
    // Packed anew and saved, it is the body the cases ship (cases/paper/
    // bottom_zone_body.h5, which the main job loads) bit for bit: a change to the
    // packing or the neighbour list that moved a bit would part the two.
    const fs::path fresh = temp_dir("paper_bottom_zone_file") / "fresh.h5";
    const auto s = run_case("bottom_zone_body", "--set body.file=" + fresh.string());
    const fs::path case_file = source_dir() / "cases/paper/bottom_zone_body.toml";
    const std::uint64_t fp = abrade::core::fingerprint(
        abrade::core::packing_params(abrade::core::CaseFile::load(case_file)));
    const auto packed = abrade::viz::load_body(fresh, fp);
    const auto shipped =
        abrade::viz::load_body(source_dir() / "cases/paper/bottom_zone_body.h5", fp);
    ASSERT_TRUE(packed && shipped);
    ASSERT_EQ(packed->elements.size(), shipped->elements.size());
    const auto count = static_cast<size_t>(packed->elements.size());
    EXPECT_EQ(std::memcmp(packed->elements.position.data(), shipped->elements.position.data(),
                          count * sizeof(abrade::Vec3)),
              0);
    EXPECT_EQ(packed->elements.radius, shipped->elements.radius);
    EXPECT_EQ(packed->beams.i, shipped->beams.i);
    EXPECT_EQ(packed->beams.j, shipped->beams.j);
    EXPECT_EQ(packed->beams.length0, shipped->beams.length0);
    const int n = s["n_elements"];
    std::printf("bottom zone: %d elements (paper 5,448): %+.1f %%\n", n,
                100.0 * (n - 5448) / 5448.0);
    EXPECT_NEAR(n, 5448, 0.15 * 5448);
    EXPECT_GE(s["packing_fraction_net"].get<double>(), 0.63);
}
