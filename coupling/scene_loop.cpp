// The one step loop of every scene (staggered coupling, MODEL.md section 6): the
// mechanics step explicitly; at each coupling boundary the temperatures advance over
// the interval with its heat input, then the contacts set the next interval's heat
// and conduction and the beams take the new temperatures. Output, progress, the stop
// signal, the energy watch and checkpoints are written here once for all scenes.
#include "core/errors.hpp"
#include "core/progress.hpp"
#include "core/stop_signal.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/scene.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace abrade::coupling {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The contacts' conduction over the next interval (effect contact_conduction): every
// touching pair no intact beam joins, contact radius a = sqrt(R_eff overlap), or with
// contact.conduction_radius = hertz the real contact's for the spring's force.
void conduct_contacts(Scene& s) {
    if (!s.heat || !s.mech || !s.heat->contact_conduction) return;
    const thermal::ContactRadius& radius = s.heat->contact_radius;
    std::vector<thermal::ThermalNetwork::ContactPair> pairs;
    for (const auto& t : s.mech->contacts->touching_pairs(s.mech->s, s.mech->beams.get()))
        pairs.push_back({t.i, t.j, radius(t.r_eff, t.overlap)});
    s.heat->set_contacts(pairs);
}

// What the contacts at the start of an interval give the heat: the sources' powers.
void heat_from_contacts(Scene& s) {
    if (!s.heat || !s.mech) return;
    if (!s.sweep) {
        s.heat->set_contact_forces(s.mech->contacts->plane_normal_force());
        return;
    }
    // Swept debris touched the workpiece at the last force evaluation, but has left
    // with it: its share of the next interval's friction heat goes to what stays.
    std::vector<double> fn = s.mech->contacts->plane_normal_force();
    for (size_t e = 0; e < fn.size(); ++e)
        if (mechanics::removed(s.mech->s.fixed[e])) fn[e] = 0.0;
    s.heat->set_contact_forces(fn);
}

// Effect debris_removal: the third body the sliding workpiece rubs leaves with it.
void sweep_debris(Scene& s) {
    if (s.sweep) s.wear->sweep(s.mech->s, s.mech->contacts->plane_friction_power());
}

void temperatures_to_beams(Scene& s) {
    if (s.heat && s.mech && s.mech->beams && s.beam_temperature.active())
        s.beam_temperature.apply(*s.mech->beams, s.heat->temperatures());
}

void output(Scene& s, double t) {
    std::vector<double> row{t};
    if (s.wear) {
        s.wear->add_row(row);
        row.insert(row.end(),
                   {static_cast<double>(s.mech->contacts->touching()), s.mech->s.kinetic_energy(),
                    static_cast<double>(s.mech->escape->count())});
    }
    if (s.mech && s.mech->settling) {
        const double a = s.mech->contacts->touching_area();
        // The largest ratios since the last row: a row's instant would miss the peaks.
        const auto [grain, internal] = s.mech->watch->take_grain_window();
        row.insert(row.end(),
                   {a, std::sqrt(a / kPi), grain, internal, s.mech->take_workpiece_force()});
    }
    if (s.mech && s.mech->settling && s.heat)
        row.push_back(contact_layer_temperature(
            s.mech->s.x, s.body.elements.radius, s.mech->s.fixed, s.wear->third(),
            s.heat->temperatures(), 2.0 * s.body.report.mean_radius));
    if (s.mech && s.mech->descent) row.push_back(s.mech->descent->velocity());
    if (s.mech && s.mech->laws.plane && !s.c.names("plane").empty())
        for (const double f : s.mech->contacts->plane_forces(s.mech->s))
            row.push_back(f);
    if (s.heat)
        s.heat->add_row(row, s.body, s.broken(), !s.mech, s.mech ? &s.mech->s.fixed : nullptr);
    if (s.measures)
        s.measures->add_row(row, s.mech ? &s.mech->s : nullptr, s.start_positions,
                            s.heat ? &s.heat->temperatures() : nullptr,
                            [&s](const std::vector<Index>& set) { return s.heat->heat_into(set); });
    // The force kernel keeps no stresses; the published beam fields ask for them.
    if (s.mech && s.mech->beams && s.output.writes_fields())
        s.mech->beams->update_stress(s.mech->s);
    const std::span<const Vec3> positions =
        s.mech ? std::span<const Vec3>(s.mech->s.x) : std::span<const Vec3>();
    s.output.write(s.step, t, s.dt, row, s.body, positions);
}

nlohmann::json measures(Scene& s) {
    nlohmann::json m;
    if (s.wear) s.wear->add_measures(m, s.body);
    if (s.heat) {
        s.heat->add_measures(m, s.body, s.broken());
        if (s.mech) m["coupling_interval_steps"] = s.interval;
    }
    const double mech_s = s.loop_s - (s.heat ? s.heat->wall_s() : 0.0);
    if (s.mech) {
        s.mech->add_measures(m);
        m["wear_height_um"] = 1e6 * s.wear->height();
        m["steps"] = s.step;
        m["mechanics_wall_s"] = mech_s;
        const double steps_run = static_cast<double>(s.step - s.restart_step);
        m["element_steps_per_s"] =
            mech_s > 0 ? static_cast<double>(s.body.elements.size()) * steps_run / mech_s : 0.0;
        m["checkpoint"] = s.checkpoint;
    } else if (s.heat) {
        m["steps"] = s.heat->solver().stats().steps;
    }
    m["scene_setup_wall_s"] = s.setup_s;
    // The contact layer's temperature over the sliding (the rows after t = 0): its
    // largest and its mean, in C.
    const auto& columns = s.output.series.columns();
    const auto layer =
        std::find_if(columns.begin(), columns.end(), [](const core::SeriesColumn& c) {
            return c.name == "contact_layer_temperature";
        });
    if (layer != columns.end()) {
        const std::vector<double> rows =
            s.output.series.column(static_cast<size_t>(layer - columns.begin()));
        double top = -kInf, sum = 0.0;
        int n = 0;
        for (size_t r = 1; r < rows.size(); ++r)
            if (!std::isnan(rows[r])) {
                top = std::max(top, rows[r]);
                sum += rows[r];
                ++n;
            }
        if (n > 0) {
            m["contact_layer_peak_temperature_C"] = top - kZeroCelsius;
            m["contact_layer_mean_temperature_C"] = sum / n - kZeroCelsius;
        }
    }
    // The set measures' last row, in series.csv's units: what a test or a
    // calibration reads from a run.
    if (s.measures && s.output.series.rows() > 0) {
        const auto& cols = s.output.series.columns();
        const auto& v = s.output.series.values();
        const size_t rows = s.output.series.rows();
        const size_t first = cols.size() - s.measures->columns().size();
        nlohmann::json f, lo, hi;
        for (size_t k = first; k < cols.size(); ++k) {
            auto value = [&](size_t row) {
                return v[row * cols.size() + k] * cols[k].csv_scale + cols[k].csv_offset;
            };
            f[cols[k].csv_name] = value(rows - 1);
            // Over the rows written (a peak is as fine as run.output_interval).
            double a = value(0), b = a;
            for (size_t r = 1; r < rows; ++r) {
                a = std::min(a, value(r));
                b = std::max(b, value(r));
            }
            lo[cols[k].csv_name] = a;
            hi[cols[k].csv_name] = b;
        }
        m["measures_final"] = f;
        m["measures_min"] = lo;
        m["measures_max"] = hi;
    }
    if (!s.restarted_from.empty()) {
        m["restarted_from"] = s.restarted_from;
        m["restart_step"] = s.restart_step;
    }
    return m;
}

// run.stop_column's magnitude in a row of the series, in series.csv's units; 0 before
// the first beam broke.
double stop_value(const Scene& s, size_t row) {
    const auto& cols = s.output.series.columns();
    const auto at = [&](long c) {
        return s.output.series.values()[row * cols.size() + static_cast<size_t>(c)];
    };
    if (at(s.broken_column) == 0.0) return 0.0;
    const auto& col = cols[static_cast<size_t>(s.stop_column)];
    return std::abs(at(s.stop_column) * col.csv_scale + col.csv_offset);
}

} // namespace

nlohmann::json run_scene(Scene& s, const SceneIo& io) {
    if (!io.restart.empty()) {
        restore_checkpoint(s, io.restart);
        conduct_contacts(s); // from the restored positions and list, as at the boundary
    }
    const bool restarted = !s.restarted_from.empty();
    s.output.open(io.out, io.vtk, io.results_h5, s.body, restarted ? s.step : -1);
    // Only scenes with mechanics restart: a thermal-only run is short.
    const bool checkpoints = s.mech.has_value();
    const auto checkpoint = [&] {
        s.checkpoint = std::filesystem::absolute(io.out / "checkpoint.h5").string();
        save_checkpoint(s, s.checkpoint);
    };
    if (!restarted) {
        if (s.mech) s.mech->start(s.wear->third());
        if (s.mech && s.mech->settling) {
            // The beams settle with the strengths of the initial temperatures.
            temperatures_to_beams(s);
            core::Progress settling("settling", io.quiet);
            std::function<void()> tear;
            if (s.failure && s.mech->settling->failure)
                tear = [&s] { s.wear->tear_off(*s.mech->beams, s.mech->s.fixed, 0.0); };
            const auto r = s.mech->settle(
                s.wear->third(), tear,
                [&settling](double f, const std::string& text) { settling.update(f, text); });
            std::ostringstream os;
            os << "(" << r.steps << " steps, workpiece " << 100 * r.share << " % of the load)";
            settling.done(os.str());
        }
        heat_from_contacts(s);
        conduct_contacts(s);
        temperatures_to_beams(s);
        if (s.mech && s.beam_temperature.expands()) s.mech->beams_changed_at_start();
        output(s, 0.0);
    }
    core::Progress progress("run", io.quiet);
    const double t_end = s.c.real("run.t_end"), dt_out = s.c.real("run.output_interval");
    const double ckpt_dt = checkpoints ? s.c.real("output.checkpoint_interval") : 0.0;
    double next_ckpt =
        ckpt_dt > 0 ? (std::floor(static_cast<double>(s.step) * s.dt / ckpt_dt) + 1) * ckpt_dt
                    : kInf;
    int stopped = 0;
    // run.stop_column: its peak over the rows so far (a restart's too), and the time of
    // the row that fell below its share of it; the run ends at the next coupling
    // boundary, where a checkpoint is whole.
    double stop_peak = 0.0, fell_at = -1.0;
    if (s.stop_column >= 0)
        for (size_t r = 0; r < s.output.series.rows(); ++r)
            stop_peak = std::max(stop_peak, stop_value(s, r));
    bool fell = false;
    const auto t_loop = Clock::now();
    const long first = s.step + 1;
    try {
        for (long step = first; step <= s.n_steps; ++step) {
            s.step = step;
            const double t = s.time_of(step);
            if (s.mech) {
                s.mech->step(step, t, s.wear->third());
                if (s.failure) s.wear->tear_off(*s.mech->beams, s.mech->s.fixed, t);
            }
            const bool boundary = s.coupling_boundary(step);
            if (s.heat && boundary) {
                const auto t0 = Clock::now();
                // The interval's friction work heats it (effect friction_heating).
                if (s.mech && s.heat->friction_heating())
                    s.heat->set_friction_work(s.mech->take_friction_work(), t);
                s.heat->advance(t);
                if (s.mech) {
                    if (s.melting > 0)
                        s.wear->melt(*s.mech->beams, s.mech->s, s.heat->temperatures(), s.melting,
                                     t);
                    sweep_debris(s);
                    s.heat->track_peaks(s.wear->third(), s.mech->s.fixed);
                    heat_from_contacts(s);
                    conduct_contacts(s);
                    s.heat->reinit(); // the sources jumped: restart the BDF history
                }
                temperatures_to_beams(s);
                s.heat->add_wall_s(seconds_since(t0));
            }
            if (!s.heat && boundary) sweep_debris(s);
            if (s.mech) s.mech->after_step(step, t, s.wear->third());
            // The last step writes a row too; only a row on the output grid moves it on,
            // so a run continued from this one's end keeps the grid's next row.
            const bool due = t >= static_cast<double>(s.next_output) * dt_out - 0.5 * s.dt;
            const bool out_now = due || step == s.n_steps;
            // A stop request waits for the coupling boundary, where the state is whole.
            stopped = boundary ? core::stop_requested() : 0;
            const bool rest = boundary && s.mech && s.mech->at_rest();
            const bool fell_now = boundary && fell;
            if (out_now || stopped || rest || fell_now) {
                output(s, t);
                if (s.stop_column >= 0 && !fell) {
                    const double v = stop_value(s, s.output.series.rows() - 1);
                    stop_peak = std::max(stop_peak, v);
                    if (stop_peak > 0 && v < s.stop_below_peak * stop_peak) {
                        fell = true;
                        fell_at = t;
                    }
                }
                if (due) ++s.next_output;
                std::ostringstream text;
                text.precision(3);
                text << "t = " << t * 1e3 << " ms, " << step << " steps, "
                     << static_cast<double>(step - first + 1) /
                            std::max(seconds_since(t_loop), 1e-9)
                     << " steps/s";
                progress.update(t / t_end, text.str());
            }
            if (boundary && t >= next_ckpt - 0.5 * s.dt && step < s.n_steps) {
                checkpoint();
                next_ckpt = (std::floor(t / ckpt_dt) + 1) * ckpt_dt;
            }
            if (stopped || rest || (fell && boundary)) break;
        }
    } catch (const NumericalError&) {
        // What the run had stays readable: the series so far goes into results.h5.
        s.output.write_series();
        throw;
    }
    if (checkpoints) checkpoint();
    s.output.write_series();
    progress.done(
        stopped ? (checkpoints ? "(stopped by signal, checkpoint written)" : "(stopped by signal)")
        : fell  ? "(stopped: " + s.c.string("run.stop_column") + " fell below " +
                     std::to_string(std::lround(100 * s.stop_below_peak)) + " % of its peak)"
               : "");
    s.loop_s = seconds_since(t_loop);
    nlohmann::json m = measures(s);
    if (stopped) m["stopped_by_signal"] = stopped;
    if (fell)
        m["stopped_below_peak"] = {
            {"column", s.c.string("run.stop_column")}, {"peak", stop_peak}, {"time_s", fell_at}};
    return m;
}

} // namespace abrade::coupling
