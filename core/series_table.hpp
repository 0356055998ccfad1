#pragma once
// The scalar series of a run, one row per output time, kept in SI units. series.csv
// shows each column in its display unit (mm3, um, C); results.h5 and checkpoints
// keep the SI values, so a restarted run can write the whole series again.
#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace abrade::core {

struct SeriesColumn {
    std::string name;     ///< in results.h5, e.g. "wear_volume"
    std::string unit;     ///< SI unit, "-" for a count
    std::string csv_name; ///< in series.csv, with its display unit, e.g. "wear_volume_mm3"
    double csv_scale = 1.0, csv_offset = 0.0; ///< display = SI * scale + offset
};

class SeriesTable {
  public:
    SeriesTable() = default;
    explicit SeriesTable(std::vector<SeriesColumn> columns) : columns_(std::move(columns)) {}

    const std::vector<SeriesColumn>& columns() const { return columns_; }
    std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
    /// Row-major, rows() x columns().size().
    const std::vector<double>& values() const { return values_; }
    void set_values(std::vector<double> values) { values_ = std::move(values); }
    void add_row(const std::vector<double>& row) {
        values_.insert(values_.end(), row.begin(), row.end());
    }
    /// Column c over every row.
    std::vector<double> column(std::size_t c) const {
        std::vector<double> out;
        for (std::size_t r = 0; r < rows(); ++r)
            out.push_back(values_[r * columns_.size() + c]);
        return out;
    }
    void write_csv_header(std::ostream& os) const {
        for (std::size_t c = 0; c < columns_.size(); ++c)
            os << (c ? "," : "") << columns_[c].csv_name;
        os << "\n";
    }
    void write_csv_row(std::ostream& os, std::size_t r) const {
        for (std::size_t c = 0; c < columns_.size(); ++c) {
            const SeriesColumn& col = columns_[c];
            os << (c ? "," : "")
               << values_[r * columns_.size() + c] * col.csv_scale + col.csv_offset;
        }
        os << "\n";
    }

  private:
    std::vector<SeriesColumn> columns_;
    std::vector<double> values_;
};

} // namespace abrade::core
