#include "coupling/run_case.hpp"

#include "core/body_builder.hpp"
#include "core/case_file.hpp"
#include "core/errors.hpp"
#include "core/field_registry.hpp"
#include "core/progress.hpp"
#include "viz/body_file.hpp"
#include "viz/vtk_series.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>

namespace abrade::coupling {

namespace fs = std::filesystem;

namespace {

// The nearest existing folder on the way to dir must be writable, and dir itself
// (if it exists) a writable folder. Checked before any work, creating nothing.
void check_writable(const fs::path& dir) {
    fs::path p = fs::absolute(dir);
    if (fs::exists(p) && !fs::is_directory(p))
        throw InputError(dir.string(), 0, "output path exists and is not a directory");
    while (!fs::exists(p) && p.has_parent_path() && p != p.parent_path())
        p = p.parent_path();
    // Permission bits do not bind root, so probe with a file that is removed at once.
    const fs::path probe = p / (".abrade_write_probe_" + std::to_string(getpid()));
    const int fd =
        fs::is_directory(p) ? open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0600) : -1;
    if (fd < 0)
        throw InputError(dir.string(), 0,
                         "output directory cannot be written (" + p.string() +
                             (fs::is_directory(p) ? " refuses new files)" : " is not a folder)"));
    close(fd);
    fs::remove(probe);
}

fs::path results_dir(const RunOptions& o, const core::CaseFile& c) {
    return o.output_dir.empty() ? fs::path("runs") / c.string("case.name") : o.output_dir;
}

struct Prepared {
    core::CaseFile c;
    core::PackingParams packing;
    fs::path out;
};

Prepared prepare(const RunOptions& o) {
    core::CaseFile c = core::CaseFile::load(o.case_file, o.overrides);
    core::PackingParams p = core::packing_params(c);
    if (c.has("sets.zone_height") && c.real("sets.zone_height") >= p.shape.bbox_max().z())
        c.fail("sets.zone_height", "the zone plane is at or above the body's top (" +
                                       std::to_string(p.shape.bbox_max().z()) + " m)");
    fs::path out = results_dir(o, c);
    check_writable(out);
    return {std::move(c), p, std::move(out)};
}

void write_json_atomically(const nlohmann::json& j, const fs::path& file) {
    const fs::path tmp = file.string() + ".tmp";
    {
        std::ofstream os(tmp);
        os << j.dump(2) << "\n";
        if (!os) throw std::runtime_error("cannot write " + tmp.string());
    }
    fs::rename(tmp, file);
}

} // namespace

void check_case(const RunOptions& options) {
    (void)prepare(options);
}

fs::path run_case(const RunOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    Prepared prep = prepare(options);
    const core::CaseFile& c = prep.c;

    // The body: from its file when it holds this body, else packed (and saved).
    core::Body body;
    std::string body_source = "packed";
    const std::string body_file = c.string("body.file");
    const fs::path body_path = body_file.empty() ? fs::path() : c.dir() / body_file;
    const std::uint64_t fp = core::fingerprint(prep.packing);
    if (auto loaded = body_path.empty() ? std::nullopt : viz::load_body(body_path, fp)) {
        body = std::move(*loaded);
        body.shape = prep.packing.shape;
        core::measure_packing(body);
        body_source = "file";
    } else {
        core::Progress progress("packing", options.quiet);
        body = core::pack(prep.packing,
                          [&](double f, const std::string& what) { progress.update(f, what); });
        progress.done("(" + std::to_string(body.elements.size()) + " elements)");
    }
    core::make_sets(c, body);

    // Validation is over: from here on the results directory is written.
    fs::create_directories(prep.out);
    if (!body_path.empty() && body_source == "packed") viz::save_body(body, body_path);

    core::FieldRegistry fields;
    if (c.boolean("output.vtk")) {
        viz::VtkSeries vtk(prep.out / "vtk");
        vtk.write(0.0, body, fields);
    }

    const auto& r = body.report;
    nlohmann::json s;
    s["case"] = c.string("case.name");
    s["case_file"] = fs::absolute(options.case_file).string();
    s["version"] = ABRADE_VERSION;
    s["shape"] = core::to_string(body.shape.kind);
    s["body_source"] = body_source;
    s["n_elements"] = r.n_elements;
    s["n_beams"] = r.n_beams;
    s["mean_radius_m"] = r.mean_radius;
    s["mean_coordination"] = r.mean_coordination;
    s["packing_fraction"] = r.packing_fraction;
    s["packing_fraction_net"] = r.packing_fraction_net;
    s["max_overlap"] = r.max_overlap;
    s["mean_overlap"] = r.mean_overlap;
    s["packing_iterations"] = r.iterations;
    s["packing_residual_force"] = r.residual_force;
    s["packing_wall_s"] = r.wall_s;
    nlohmann::json sets;
    for (const auto& name : body.sets.names())
        sets[name] = body.sets.get(name).size();
    s["sets"] = sets;
    s["effects"] = nlohmann::json::array();
    s["steps"] = 0;
    s["t_end_s"] = 0.0;
    s["keys"] = c.given();
    s["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_json_atomically(s, prep.out / "summary.json");
    return prep.out;
}

} // namespace abrade::coupling
