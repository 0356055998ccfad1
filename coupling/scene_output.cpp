#include "coupling/scene_output.hpp"

#include <stdexcept>

namespace abrade::coupling {

void SceneOutput::open(const std::filesystem::path& dir, bool vtk, bool h5, const core::Body& body,
                       long resume_step) {
    if (vtk) {
        vtk_.emplace(dir / "vtk");
        if (resume_step >= 0) vtk_->resume(vtk_times_);
    }
    if (h5) results_.emplace(dir / "results.h5", body, resume_step);
    csv_.open(dir / "series.csv");
    csv_.precision(10);
    series.write_csv_header(csv_);
    for (size_t r = 0; r < series.rows(); ++r)
        series.write_csv_row(csv_, r);
}

void SceneOutput::write(long step, double t, double dt, const std::vector<double>& row,
                        const core::Body& body, std::span<const Vec3> positions) {
    series.add_row(row);
    series.write_csv_row(csv_, series.rows() - 1);
    csv_.flush();
    if (vtk_) vtk_->write(t, body, fields, positions);
    if (results_) results_->write_step(step, t, dt, fields, positions);
}

double SceneOutput::bytes_per_output(const core::Body& body, bool vtk, bool h5) const {
    const auto elements = static_cast<double>(body.elements.size());
    const auto beams = static_cast<double>(body.beams.size());
    double one = 3 * sizeof(double) * elements; // the positions
    for (const core::Field& f : fields.all()) {
        const double count = f.where == core::FieldLocation::Element ? elements : beams;
        one += count * f.components * (f.real ? sizeof(double) : sizeof(unsigned char));
    }
    return one * ((h5 ? 1 : 0) + (vtk ? 1 : 0));
}

void SceneOutput::write_series() {
    if (results_) results_->write_series(series);
}

void SceneOutput::save(core::StateWriter& out) const {
    out.reals("series", series.values());
    out.count("series_columns", static_cast<long>(series.columns().size()));
    out.reals("vtk_times", vtk_ ? vtk_->times() : vtk_times_);
}

void SceneOutput::restore(const core::StateReader& in) {
    std::vector<double> values = in.reals("series");
    if (values.size() % series.columns().size() != 0 ||
        in.count("series_columns") != static_cast<long>(series.columns().size()))
        throw std::runtime_error("restart: the checkpoint's series does not match this scene");
    series.set_values(std::move(values));
    vtk_times_ = in.reals("vtk_times");
}

} // namespace abrade::coupling
