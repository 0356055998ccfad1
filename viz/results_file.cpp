#include "viz/results_file.hpp"

#include "viz/h5_handle.hpp"

#include <stdexcept>
#include <string>

namespace abrade::viz {

namespace fs = std::filesystem;

namespace {

H5Handle open_rw(const fs::path& file) {
    return {H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "opening " + file.string()};
}

void write_dataset(hid_t group, const std::string& name, const std::vector<double>& values,
                   Index rows, int components, const std::string& unit) {
    std::vector<hsize_t> dims{static_cast<hsize_t>(rows)};
    if (components > 1) dims.push_back(static_cast<hsize_t>(components));
    h5::write(group, name, values, dims, unit);
    const H5Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, name);
    h5::set_attr(set, "unitSI", 1.0);
}

void write_flags(hid_t group, const std::string& name, const std::vector<unsigned char>& values,
                 Index rows, int components) {
    std::vector<hsize_t> dims{static_cast<hsize_t>(rows)};
    if (components > 1) dims.push_back(static_cast<hsize_t>(components));
    h5::write(group, name, values, dims, "-");
    const H5Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, name);
    h5::set_attr(set, "unitSI", 1.0);
}

void write_fields(hid_t group, const core::FieldRegistry& fields, core::FieldLocation where,
                  Index rows) {
    for (const core::Field& f : fields.all()) {
        if (f.where != where) continue;
        if (f.real) {
            const auto v = f.real();
            if (static_cast<Index>(v.size()) != rows * f.components)
                throw std::logic_error("field " + f.name + " has the wrong size");
            write_dataset(group, f.name, {v.begin(), v.end()}, rows, f.components, f.unit);
        } else if (f.flag) {
            const auto v = f.flag();
            write_flags(group, f.name, {v.begin(), v.end()}, rows, f.components);
        }
    }
}

// Steps already in /data, as numbers.
std::vector<long> steps_in(hid_t file) {
    std::vector<long> out;
    if (!h5::exists(file, "data")) return out;
    const H5Handle data = h5::open_group(file, "data");
    for (const std::string& name : h5::children(data))
        out.push_back(std::stol(name));
    return out;
}

} // namespace

ResultsFile::ResultsFile(fs::path file, const core::Body& body, long resume_after_step)
    : file_(std::move(file)), n_elements_(body.elements.size()), n_beams_(body.beams.size()) {
    if (resume_after_step >= 0 && fs::exists(file_)) {
        bool same = false;
        try {
            const H5Handle f = open_rw(file_);
            const H5Handle b = h5::open_group(f, "body");
            same = static_cast<Index>(h5::read_doubles(b, "radius").size()) == n_elements_;
            if (same) {
                const H5Handle data = h5::open_group(f, "data");
                for (const long s : steps_in(f))
                    if (s > resume_after_step)
                        H5Ldelete(data, std::to_string(s).c_str(), H5P_DEFAULT);
            }
        } catch (const std::runtime_error&) {
            same = false; // unreadable: start a new file
        }
        if (same) return;
    }
    create(body);
}

void ResultsFile::create(const core::Body& body) {
    const fs::path tmp = file_.string() + ".tmp";
    {
        const H5Handle f = h5::create_file(tmp.string());
        h5::set_attr(f, "format", "abrade-results");
        h5::set_attr(f, "abrade_version", ABRADE_VERSION);
        h5::set_attr(f, "iterationEncoding", "groupBased");
        h5::set_attr(f, "iterationFormat", "/data/%T/");
        const H5Handle b = h5::create_group(f, "body");
        const auto& e = body.elements;
        write_dataset(b, "radius", e.radius, e.size(), 1, "m");
        std::vector<double> x;
        for (const Vec3& p : e.position)
            x.insert(x.end(), {p.x(), p.y(), p.z()});
        write_dataset(b, "reference_position", x, e.size(), 3, "m");
        std::vector<int> ends;
        for (Index k = 0; k < body.beams.size(); ++k)
            ends.insert(ends.end(),
                        {static_cast<int>(body.beams.i[k]), static_cast<int>(body.beams.j[k])});
        h5::write(b, "beam_ends", ends, {static_cast<hsize_t>(body.beams.size()), 2}, "-");
        write_dataset(b, "length0", body.beams.length0, body.beams.size(), 1, "m");
        const H5Handle sets = h5::create_group(b, "sets");
        for (const std::string& name : body.sets.names()) {
            std::vector<int> idx;
            for (const Index i : body.sets.get(name))
                idx.push_back(static_cast<int>(i));
            h5::write(sets, name, idx, {static_cast<hsize_t>(idx.size())}, "-");
        }
        (void)h5::create_group(f, "data");
    }
    fs::rename(tmp, file_);
}

void ResultsFile::write_step(long step, double time, double dt, const core::FieldRegistry& fields,
                             std::span<const Vec3> positions) {
    const H5Handle f = open_rw(file_);
    const H5Handle data = h5::open_group(f, "data");
    const H5Handle g = h5::create_group(data, std::to_string(step));
    h5::set_attr(g, "time", time);
    h5::set_attr(g, "dt", dt);
    h5::set_attr(g, "timeUnitSI", 1.0);
    const H5Handle el = h5::create_group(g, "elements");
    if (!positions.empty()) {
        std::vector<double> x;
        x.reserve(3 * positions.size());
        for (const Vec3& p : positions)
            x.insert(x.end(), {p.x(), p.y(), p.z()});
        write_dataset(el, "position", x, n_elements_, 3, "m");
    }
    write_fields(el, fields, core::FieldLocation::Element, n_elements_);
    const H5Handle bm = h5::create_group(g, "beams");
    write_fields(bm, fields, core::FieldLocation::Beam, n_beams_);
    H5Fflush(f, H5F_SCOPE_GLOBAL);
}

void ResultsFile::write_series(const core::SeriesTable& series) {
    const H5Handle f = open_rw(file_);
    if (h5::exists(f, "series")) H5Ldelete(f, "series", H5P_DEFAULT);
    const H5Handle g = h5::create_group(f, "series");
    const auto rows = static_cast<Index>(series.rows());
    for (size_t c = 0; c < series.columns().size(); ++c)
        write_dataset(g, series.columns()[c].name, series.column(c), rows, 1,
                      series.columns()[c].unit);
}

} // namespace abrade::viz
