#pragma once
// ParaView output: vtk/elements.pvd and vtk/beams.pvd, time-stamped collections
// of .vtp files (appended raw binary, zlib). Elements are points carrying their
// radius, set membership and every published element field; beams are lines.
// The .pvd files are rewritten after every step, so a stopped run stays readable.
#include "core/body.hpp"
#include "core/field_registry.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace abrade::viz {

class VtkSeries {
  public:
    explicit VtkSeries(std::filesystem::path vtk_dir);
    /// Writes one output step. positions: current element centres (defaults to the body's).
    void write(double time, const core::Body& body, const core::FieldRegistry& fields,
               std::span<const Vec3> positions = {});
    int steps() const { return static_cast<int>(times_.size()); }
    const std::vector<double>& times() const { return times_; }
    /// A restarted run continues the numbering after the steps written before it.
    void resume(std::vector<double> times) { times_ = std::move(times); }

  private:
    void write_pvd(const std::string& name) const;
    std::filesystem::path dir_;
    std::vector<double> times_;
};

} // namespace abrade::viz
