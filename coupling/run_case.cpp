#include "coupling/run_case.hpp"

#include "core/body_builder.hpp"
#include "core/case_file.hpp"
#include "core/case_sets.hpp"
#include "core/errors.hpp"
#include "core/field_registry.hpp"
#include "core/progress.hpp"
#include "core/series_table.hpp"
#include "core/stop_signal.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/effect_registry.hpp"
#include "coupling/heat_stage.hpp"
#include "coupling/run_prepare.hpp"
#include "coupling/scene.hpp"
#include "coupling/set_measures.hpp"
#include "coupling/workpieces.hpp"
#include "viz/body_file.hpp"
#include "viz/results_file.hpp"
#include "viz/vtk_series.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

namespace abrade::coupling {

namespace fs = std::filesystem;

namespace {

// Whether a new file can be made in the folder. Permission bits do not bind root, so
// it probes with a file that is removed at once.
bool accepts_new_files(const fs::path& folder) {
    const fs::path probe = folder / (".abrade_write_probe_" + std::to_string(getpid()));
    const int fd =
        fs::is_directory(folder) ? open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0600) : -1;
    if (fd < 0) return false;
    close(fd);
    fs::remove(probe);
    return true;
}

// The nearest existing folder on the way to dir must be writable, and dir itself
// (if it exists) a writable folder. Checked before any work, creating nothing.
void check_writable(const fs::path& dir) {
    fs::path p = fs::absolute(dir);
    if (fs::exists(p) && !fs::is_directory(p))
        throw InputError(dir.string(), 0, "output path exists and is not a directory");
    while (!fs::exists(p) && p.has_parent_path() && p != p.parent_path())
        p = p.parent_path();
    if (!accepts_new_files(p))
        throw InputError(dir.string(), 0,
                         "output directory cannot be written (" + p.string() +
                             (fs::is_directory(p) ? " refuses new files)" : " is not a folder)"));
}

// body.file: the body it holds, or none when it holds another (or does not exist yet);
// then the body is packed and saved there, so its folder must take it, which is
// checked before the packing's minutes rather than after them.
std::optional<core::Body> body_from_file(const core::CaseFile& c, const fs::path& file,
                                         std::uint64_t fingerprint) {
    std::optional<core::Body> body;
    try {
        body = viz::load_body(file, fingerprint);
    } catch (const std::runtime_error& e) {
        c.fail("body.file", file.string() + " cannot be read as a body (" + e.what() +
                                "); remove it and the body is packed and saved there anew");
    }
    if (body) return body;
    const fs::path folder = fs::absolute(file).parent_path();
    if (!fs::is_directory(folder))
        c.fail("body.file",
               "the folder " + folder.string() + " does not exist: the packed body is saved there");
    if (!accepts_new_files(folder))
        c.fail("body.file", "the folder " + folder.string() +
                                " refuses new files: the packed body is saved there");
    return body;
}

// The memory the body will need against what the machine has free: refused before
// the packing (body.element_count allows 5e7 elements, about 125 GB; past the free
// memory the kernel kills the run, its minutes of packing lost).
void check_memory_budget(const core::CaseFile& c, const core::PackingParams& p) {
    // Measured: 1.6 kB per element packing a 50,000-element box with its beams, 2 kB
    // in the coupled bridge (13,072 elements, 52 MB); 30 MB for the program itself.
    constexpr double kPerElement = 2.5e3, kBase = 30e6;
    double available = 0.0; // bytes; MemAvailable in /proc/meminfo (Linux)
    if (const char* test = std::getenv("ABRADE_TEST_MEMORY_AVAILABLE")) {
        available = std::atof(test); // test hook: a machine with this much free
    } else {
        std::ifstream in("/proc/meminfo");
        std::string name;
        double kb = 0;
        std::string unit;
        while (in >> name >> kb >> unit)
            if (name == "MemAvailable:") available = kb * 1024.0;
    }
    if (available <= 0) return; // not known: nothing to say
    const double n = static_cast<double>(core::element_count(p));
    const double need = kBase + kPerElement * n;
    if (need <= available) return;
    std::ostringstream os;
    os.precision(3);
    os << "the body's " << static_cast<long>(n) << " elements would need about " << need / 1e9
       << " GB of memory (about 2.5 kB each), more than the " << available / 1e9
       << " GB this machine has free";
    c.fail(c.has("body.element_count") ? "body.element_count" : "body.element_radius", os.str());
}

fs::path results_dir(const RunOptions& o, const core::CaseFile& c) {
    return o.output_dir.empty() ? fs::path("runs") / c.string("case.name") : o.output_dir;
}

} // namespace

void check_mechanics_keys(const core::CaseFile& c, const std::vector<std::string>& effects) {
    if (c.has("initial.strain") && c.reals("initial.strain").size() != 3)
        c.fail("initial.strain", "expected three values [ex, ey, ez]");
    if (!c.string("run.stop_column").empty() && !listed(effects, "failure"))
        c.fail("run.stop_column", "it ends a test to failure once the sample has broken: "
                                  "the case has no effect failure");
    if (any_mechanical(effects)) return;
    for (const char* k : {"initial.strain", "run.rest_tolerance", "run.rest_check_interval",
                          "damping.local", "damping.viscous", "damping.set"})
        if (c.has(k))
            c.fail(k, "only a mechanical scene reads this key, and the case lists no mechanical "
                      "effect");
}

Prepared prepare(const RunOptions& o) {
    core::CaseFile c = core::CaseFile::load(o.case_file, o.overrides);
    core::PackingParams p = core::packing_params(c);
    if (c.has("sets.zone_height") && c.real("sets.zone_height") >= p.shape.bbox_max().z()) {
        std::ostringstream os;
        os << "the zone plane is at or above the body's top (" << p.shape.bbox_max().z() << " m)";
        c.fail("sets.zone_height", os.str());
    }
    core::check_case_sets(c); // before the effects: conditions name their sets
    const std::vector<std::string> effects = checked_effects(c);
    check_effect_keys(c, p.shape, effects);
    check_thermal_keys(c, p.shape);
    check_mechanics_keys(c, effects);
    check_measure_keys(c, effects);
    check_calibration_keys(c);
    check_workpieces(c, effects);

    if (!o.restart.empty()) {
        if (!any_mechanical(effects))
            throw InputError(o.restart.string(), 0,
                             "restart: only scenes with mechanics are restarted (a thermal-only "
                             "run is short; run it again)");
        (void)read_checkpoint_header(o.restart); // a missing or foreign file stops here
    }
    fs::path out = results_dir(o, c);
    check_writable(out);
    check_memory_budget(c, p);
    return {std::move(c), p, std::move(out), std::move(effects)};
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

void check_case(const RunOptions& options) {
    (void)prepare(options);
}

namespace {

// The outputs a run will write against the disk they go to: refused before any work
// when they cannot fit (a run that fills the disk takes the machine's other work with
// it: the main job with an output every six steps asked for about 22 GB).
void check_output_budget(const core::CaseFile& c, const Scene& s, const core::Body& body,
                         const fs::path& out) {
    const double dt_out = c.real("run.output_interval");
    const double steps = static_cast<double>(s.n_steps);
    const double outputs = std::min(steps, std::floor(c.real("run.t_end") / dt_out)) + 2;
    const bool vtk = c.boolean("output.vtk"), h5 = c.boolean("output.results_h5");
    const double bytes = outputs * s.output.bytes_per_output(body, vtk, h5);
    fs::path where = fs::absolute(out);
    while (!fs::exists(where) && where.has_parent_path() && where != where.parent_path())
        where = where.parent_path();
    std::error_code ec;
    const fs::space_info space = fs::space(where, ec);
    if (ec || bytes <= static_cast<double>(space.available)) return;
    std::ostringstream os;
    os.precision(3);
    os << outputs << " outputs of the fields would take about " << bytes / 1e9 << " GB ("
       << (h5 ? "results.h5" : "") << (h5 && vtk ? " and " : "") << (vtk ? "vtk/" : "")
       << "), more than the " << static_cast<double>(space.available) / 1e9 << " GB free under "
       << where.string()
       << ": raise run.output_interval, or set output.results_h5 = false and output.vtk = "
          "false (series.csv and summary.json are always written)";
    c.fail("run.output_interval", os.str());
}

// What a finished run's figures say about its case: legal, but past what the material
// or the heat's books allow. Said on stderr and in summary.json, not only stored.
std::vector<std::string> result_warnings(const nlohmann::json& s, const core::CaseFile& c,
                                         const std::vector<std::string>& effects) {
    std::vector<std::string> out;
    // A temperature the material cannot have, from a case without the melting effect
    // (the paper's fixed patch, or a scene that leaves it out).
    const bool melting = listed(effects, "melting");
    const double melt = c.real("material.melting_temperature");
    if (!melting && s.contains("peak_temperature_C") && s["peak_temperature_C"] > melt) {
        std::ostringstream os;
        os << "peak temperature " << s["peak_temperature_C"].get<double>()
           << " C is above material.melting_temperature (" << melt
           << " C); without the effect melting no element leaves the body there";
        out.push_back(os.str());
    }
    // Books that do not close: a solver held too loosely (thermal.rtol, thermal.atol).
    if (s.contains("thermal_energy_balance_error") && s["thermal_energy_balance_error"] > 1e-2) {
        const double error = s["thermal_energy_balance_error"].get<double>();
        std::ostringstream os;
        os << "thermal_energy_balance_error " << error << ": the heat's books close only within "
           << 100 * error
           << " % (the shipped cases within 2e-4); tighten thermal.rtol and thermal.atol, or "
              "use thermal.solver = \"explicit\"";
        out.push_back(os.str());
    }
    // Contacts deeper than a linear law means (the energy watch said so when it came).
    if (s.contains("contact_depth_max") && s["contact_depth_max"] >= 0.5) {
        std::ostringstream os;
        os << "contact_depth_max " << s["contact_depth_max"].get<double>()
           << ": an overlap past half an element's radius, where a linear contact is meant for "
              "small ones (the shipped cases stay under 0.2); raise contact.stiffness";
        out.push_back(os.str());
    }
    return out;
}

} // namespace

RunResult run_case(const RunOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    Prepared prep = prepare(options);
    const core::CaseFile& c = prep.c;

    // The body: from its file when it holds this body, else packed (and saved).
    core::Body body;
    std::string body_source = "packed";
    const std::string body_file = c.string("body.file");
    const fs::path body_path = body_file.empty() ? fs::path() : c.dir() / body_file;
    const std::uint64_t fp = core::fingerprint(prep.packing);
    if (auto loaded = body_path.empty() ? std::nullopt : body_from_file(c, body_path, fp)) {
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
    // The body file keeps the body as packed (the scene moves it onto the workpiece).
    if (!body_path.empty() && body_source == "packed") viz::save_body(body, body_path);
    const core::FloaterBonds floaters = core::bond_floaters(body, prep.packing.min_beams);
    core::make_sets(c, body);
    check_thermal_sets(c, body);
    // The scene is built before the results directory is written: its builders check
    // what needs the body (the sets of conditions and measures, heated regions).
    std::unique_ptr<Scene> scene;
    if (!prep.effects.empty()) scene = build_scene(c, body, prep.effects);
    std::vector<std::string> warnings = scene ? scene->warnings : std::vector<std::string>{};
    if (scene) check_output_budget(c, *scene, body, prep.out);
    for (const std::string& w : warnings)
        std::cerr << "abrade: warning: " << w << "\n";

    // Validation is over: from here on the results directory is written.
    fs::create_directories(prep.out);

    nlohmann::json stage_s = nlohmann::json::object();
    nlohmann::json measures = nlohmann::json::object();
    const double t_end = prep.effects.empty() ? 0.0 : c.real("run.t_end");

    const auto& r = body.report;
    nlohmann::json s;
    s["case"] = c.string("case.name");
    s["case_file"] = fs::absolute(options.case_file).string();
    s["version"] = ABRADE_VERSION;
    s["shape"] = core::to_string(body.shape.kind);
    s["body_source"] = body_source;
    s["n_elements"] = r.n_elements;
    s["n_beams"] = r.n_beams;
    if (prep.packing.min_beams > 0) {
        s["floater_beams"] = floaters.added;
        s["floaters_left"] = floaters.left;
    }
    s["effects"] = prep.effects;
    s["t_end_s"] = t_end;
    s["keys"] = c.given();

    try {
        if (prep.effects.empty()) {
            const core::FieldRegistry none;
            if (c.boolean("output.vtk")) viz::VtkSeries(prep.out / "vtk").write(0.0, body, none);
            if (c.boolean("output.results_h5"))
                viz::ResultsFile(prep.out / "results.h5", body).write_step(0, 0.0, 0.0, none);
            measures["steps"] = 0;
        } else {
            SceneIo io;
            io.out = prep.out;
            io.vtk = c.boolean("output.vtk");
            io.results_h5 = c.boolean("output.results_h5");
            io.quiet = options.quiet;
            io.restart = options.restart;
            measures = run_scene(*scene, io);
            stage_s["setup"] = scene->setup_s;
            if (scene->mech) stage_s["mechanics"] = measures["mechanics_wall_s"];
            if (scene->heat) stage_s["thermal_solve"] = scene->heat->wall_s();
        }
    } catch (const core::StoppedBeforeRun& e) {
        s["status"] = "stopped";
        s["error"] = e.what();
        s["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        write_json_atomically(s, prep.out / "summary.json");
        throw;
    } catch (const NumericalError& e) {
        // What was written stays; the summary says why the run stopped.
        s["status"] = "numerical_failure";
        if (!warnings.empty()) s["warnings"] = warnings; // the setup's, which may say why
        s["error"] = e.what();
        s["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        write_json_atomically(s, prep.out / "summary.json");
        throw;
    }
    const int signal = measures.value("stopped_by_signal", 0);
    s["status"] = signal ? "stopped" : "completed";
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
    s["stage_wall_s"] = stage_s;
    for (const auto& [key, value] : measures.items())
        s[key] = value;
    s["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    s["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB
    for (std::string& w : result_warnings(s, c, prep.effects)) {
        std::cerr << "abrade: warning: " << w << "\n";
        warnings.push_back(std::move(w));
    }
    if (!warnings.empty()) s["warnings"] = warnings;
    write_json_atomically(s, prep.out / "summary.json");
    return {prep.out, signal};
}

} // namespace abrade::coupling
