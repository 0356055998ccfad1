#pragma once
// results.h5, an openPMD-like layout (groupBased iterations):
//   /                attributes format = "abrade-results", abrade_version,
//                    iterationEncoding = "groupBased", iterationFormat = "/data/%T/"
//   /body            radius [n], reference_position [n,3], beam_ends [m,2], length0 [m],
//                    sets/<name> (element indices)
//   /data/<step>     attributes time, dt (s), timeUnitSI = 1; one group per output step
//     elements/      position [n,3] when the elements move, then every published
//                    element field ([n] or [n,c])
//     beams/         every published beam field ([m] or [m,c])
//   /series/<name>   the scalar series, one value per output step
// Every dataset carries `unit` (SI, "-" for none) and `unitSI` = 1. A field a scene
// does not compute is not published, so it is absent here, not zero-filled. The file
// is opened and closed around each write: a run that stops leaves it readable.
#include "core/body.hpp"
#include "core/field_registry.hpp"
#include "core/series_table.hpp"

#include <filesystem>
#include <span>

namespace abrade::viz {

class ResultsFile {
  public:
    /// Creates the file with the body's static data. resume_after_step >= 0: a restart;
    /// an existing file of the same body keeps its steps up to that one, others go.
    ResultsFile(std::filesystem::path file, const core::Body& body, long resume_after_step = -1);
    void write_step(long step, double time, double dt, const core::FieldRegistry& fields,
                    std::span<const Vec3> positions = {});
    /// Replaces /series with the table (SI values, units as attributes).
    void write_series(const core::SeriesTable& series);
    const std::filesystem::path& path() const { return file_; }

  private:
    void create(const core::Body& body);
    std::filesystem::path file_;
    Index n_elements_, n_beams_;
};

} // namespace abrade::viz
