#include "viz/vtk_series.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace abrade::viz {

namespace {

std::string array_name(const core::Field& f) {
    return f.unit == "-" || f.unit.empty() ? f.name : f.name + " [" + f.unit + "]";
}

void add_field(vtkDataSetAttributes* data, const core::Field& f, vtkIdType n) {
    if (f.real) {
        const auto values = f.real();
        if (static_cast<vtkIdType>(values.size()) != n * f.components)
            throw std::logic_error("field " + f.name + " has the wrong size");
        vtkNew<vtkDoubleArray> a;
        a->SetName(array_name(f).c_str());
        a->SetNumberOfComponents(f.components);
        a->SetNumberOfTuples(n);
        std::copy(values.begin(), values.end(), a->GetPointer(0));
        data->AddArray(a);
    } else if (f.flag) {
        const auto values = f.flag();
        vtkNew<vtkUnsignedCharArray> a;
        a->SetName(array_name(f).c_str());
        a->SetNumberOfComponents(f.components);
        a->SetNumberOfTuples(n);
        std::copy(values.begin(), values.end(), a->GetPointer(0));
        data->AddArray(a);
    }
}

void write_polydata(vtkPolyData* poly, const std::filesystem::path& file) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(file.string().c_str());
    w->SetInputData(poly);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    // LZ4: zlib took two thirds of a coupled run's wall time writing these files;
    // LZ4 compresses several times faster (files somewhat larger) and ParaView and
    // VTK's readers read it.
    w->SetCompressorTypeToLZ4();
    if (w->Write() != 1) throw std::runtime_error("cannot write " + file.string());
}

} // namespace

VtkSeries::VtkSeries(std::filesystem::path vtk_dir) : dir_(std::move(vtk_dir)) {
    std::filesystem::create_directories(dir_);
}

void VtkSeries::write(double time, const core::Body& body, const core::FieldRegistry& fields,
                      std::span<const Vec3> positions) {
    const auto& e = body.elements;
    if (positions.empty()) positions = e.position;
    const vtkIdType n = e.size();
    const int step = steps();
    char tag[32];
    std::snprintf(tag, sizeof tag, "%06d", step);

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
        points->SetPoint(i, positions[i].x(), positions[i].y(), positions[i].z());

    // Elements: points with one vertex cell each.
    {
        vtkNew<vtkPolyData> poly;
        poly->SetPoints(points);
        vtkNew<vtkCellArray> verts;
        for (vtkIdType i = 0; i < n; ++i)
            verts->InsertNextCell(1, &i);
        poly->SetVerts(verts);
        vtkNew<vtkDoubleArray> radius;
        radius->SetName("radius [m]");
        radius->SetNumberOfTuples(n);
        std::copy(e.radius.begin(), e.radius.end(), radius->GetPointer(0));
        poly->GetPointData()->AddArray(radius);
        for (const std::string& name : body.sets.names()) {
            const auto flags = body.sets.flags(name, e.size());
            vtkNew<vtkUnsignedCharArray> a;
            a->SetName(("set_" + name).c_str());
            a->SetNumberOfTuples(n);
            std::copy(flags.begin(), flags.end(), a->GetPointer(0));
            poly->GetPointData()->AddArray(a);
        }
        for (const core::Field& f : fields.all())
            if (f.where == core::FieldLocation::Element) add_field(poly->GetPointData(), f, n);
        write_polydata(poly, dir_ / (std::string("elements_") + tag + ".vtp"));
    }
    // Beams: lines between element centres, with the beam fields as cell data.
    {
        vtkNew<vtkPolyData> poly;
        poly->SetPoints(points);
        vtkNew<vtkCellArray> lines;
        const auto& b = body.beams;
        for (Index k = 0; k < b.size(); ++k) {
            const vtkIdType ends[2] = {b.i[k], b.j[k]};
            lines->InsertNextCell(2, ends);
        }
        poly->SetLines(lines);
        vtkNew<vtkDoubleArray> l0;
        l0->SetName("length0 [m]");
        l0->SetNumberOfTuples(b.size());
        std::copy(b.length0.begin(), b.length0.end(), l0->GetPointer(0));
        poly->GetCellData()->AddArray(l0);
        for (const core::Field& f : fields.all())
            if (f.where == core::FieldLocation::Beam) add_field(poly->GetCellData(), f, b.size());
        write_polydata(poly, dir_ / (std::string("beams_") + tag + ".vtp"));
    }
    times_.push_back(time);
    write_pvd("elements");
    write_pvd("beams");
}

void VtkSeries::write_pvd(const std::string& name) const {
    const auto tmp = dir_ / (name + ".pvd.tmp");
    {
        std::ofstream os(tmp);
        os << "<?xml version=\"1.0\"?>\n"
              "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
              "  <Collection>\n";
        os.precision(17);
        for (size_t s = 0; s < times_.size(); ++s) {
            char tag[32];
            std::snprintf(tag, sizeof tag, "%06zu", s);
            // A run restarted into another folder lists only the steps it holds.
            if (!std::filesystem::exists(dir_ / (name + "_" + tag + ".vtp"))) continue;
            os << "    <DataSet timestep=\"" << times_[s] << "\" group=\"\" part=\"0\" file=\""
               << name << "_" << tag << ".vtp\"/>\n";
        }
        os << "  </Collection>\n</VTKFile>\n";
        if (!os) throw std::runtime_error("cannot write " + tmp.string());
    }
    std::filesystem::rename(tmp, dir_ / (name + ".pvd"));
}

} // namespace abrade::viz
