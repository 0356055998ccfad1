// The ParaView files read back with VTK's own reader.
#include "core/packing.hpp"
#include "tests/test_util.hpp"
#include "viz/vtk_series.hpp"

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

using namespace abrade;

TEST(VtkSeries, ElementsAndBeamsReadBack) {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Sphere;
    p.shape.radius = 20e-6;
    p.radius_mean = 3e-6;
    core::Body b = core::pack(p);
    b.sets.set("third_body", {0, 2});
    std::vector<double> temperature(b.elements.size(), 300.0);
    core::FieldRegistry fields;
    fields.publish({"temperature",
                    "K",
                    core::FieldLocation::Element,
                    1,
                    [&] { return std::span<const double>(temperature); },
                    {}});
    const auto dir = test::temp_dir("vtk_series");
    viz::VtkSeries vtk(dir);
    vtk.write(0.0, b, fields);
    vtk.write(1e-4, b, fields);
    const std::string pvd = test::read_file(dir / "elements.pvd");
    EXPECT_NE(pvd.find("timestep=\"0.0001\""), std::string::npos) << pvd;
    EXPECT_NE(pvd.find("elements_000001.vtp"), std::string::npos);

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir / "elements_000001.vtp").c_str());
    reader->Update();
    vtkPolyData* e = reader->GetOutput();
    ASSERT_EQ(e->GetNumberOfPoints(), b.elements.size());
    EXPECT_NEAR(e->GetPoint(5)[2], b.elements.position[5].z(), 1e-18);
    vtkDataArray* radius = e->GetPointData()->GetArray("radius [m]");
    ASSERT_NE(radius, nullptr);
    EXPECT_DOUBLE_EQ(radius->GetTuple1(3), b.elements.radius[3]);
    ASSERT_NE(e->GetPointData()->GetArray("temperature [K]"), nullptr);
    vtkDataArray* third = e->GetPointData()->GetArray("set_third_body");
    ASSERT_NE(third, nullptr);
    EXPECT_EQ(third->GetTuple1(2), 1.0);
    EXPECT_EQ(third->GetTuple1(1), 0.0);
    const std::string raw = test::read_file(dir / "elements_000001.vtp");
    EXPECT_NE(raw.find("format=\"appended\""), std::string::npos);
    EXPECT_NE(raw.find("vtkLZ4DataCompressor"), std::string::npos);

    vtkNew<vtkXMLPolyDataReader> beams;
    beams->SetFileName((dir / "beams_000000.vtp").c_str());
    beams->Update();
    EXPECT_EQ(beams->GetOutput()->GetNumberOfLines(), b.beams.size());
    ASSERT_NE(beams->GetOutput()->GetCellData()->GetArray("length0 [m]"), nullptr);
}
