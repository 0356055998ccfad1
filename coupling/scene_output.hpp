#pragma once
// What a scene writes as it runs: the fields its parts published (VTK steps and
// results.h5), the series (series.csv, and results.h5 at the end or on a failure).
// Its own state, for a restart, is the series so far and the VTK steps written.
#include "core/body.hpp"
#include "core/field_registry.hpp"
#include "core/series_table.hpp"
#include "core/state_io.hpp"
#include "viz/results_file.hpp"
#include "viz/vtk_series.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <span>

namespace abrade::coupling {

class SceneOutput final : public core::StateOwner {
  public:
    core::FieldRegistry fields;
    core::SeriesTable series;

    /// Opens the outputs in dir; on a restart (resume_step >= 0) the series so far
    /// and the VTK steps up to it are kept.
    void open(const std::filesystem::path& dir, bool vtk, bool h5, const core::Body& body,
              long resume_step);
    /// One output row and, where asked for, the fields at this step.
    void write(long step, double t, double dt, const std::vector<double>& row,
               const core::Body& body, std::span<const Vec3> positions);
    /// The series into results.h5 (at the end, and when a run fails).
    void write_series();
    bool writes_fields() const { return vtk_.has_value() || results_.has_value(); }
    /// What one output of the published fields takes on disk, estimated before the
    /// files are open: results.h5's datasets as stored, and vtk/ as much again (its LZ4
    /// only makes it smaller).
    double bytes_per_output(const core::Body& body, bool vtk, bool h5) const;

    std::string state_group() const override { return "output"; }
    void save(core::StateWriter& out) const override;
    void restore(const core::StateReader& in) override;

  private:
    std::optional<viz::VtkSeries> vtk_;
    std::optional<viz::ResultsFile> results_;
    std::ofstream csv_;
    std::vector<double> vtk_times_; ///< restored, until open()
};

} // namespace abrade::coupling
