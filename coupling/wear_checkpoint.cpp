#include "coupling/wear_checkpoint.hpp"

#include "core/errors.hpp"
#include "viz/h5_handle.hpp"

#include <unistd.h>

#include <cstring>

namespace abrade::coupling {

namespace fs = std::filesystem;
using viz::H5Handle;
namespace h5 = viz::h5;

namespace {

constexpr int kVersion = 1;

std::vector<double> flat(const std::vector<Vec3>& v) {
    std::vector<double> out;
    out.reserve(3 * v.size());
    for (const Vec3& p : v)
        out.insert(out.end(), {p.x(), p.y(), p.z()});
    return out;
}
std::vector<Vec3> vecs(const std::vector<double>& d) {
    std::vector<Vec3> out(d.size() / 3);
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
    return out;
}
void put(hid_t g, const std::string& name, const std::vector<Vec3>& v) {
    h5::write(g, name, flat(v), {static_cast<hsize_t>(v.size()), 3});
}
void put(hid_t g, const std::string& name, const std::vector<double>& v) {
    h5::write(g, name, v, {static_cast<hsize_t>(v.size())});
}
void put(hid_t g, const std::string& name, const std::vector<unsigned char>& v) {
    h5::write(g, name, v, {static_cast<hsize_t>(v.size())});
}
void put(hid_t g, const std::string& name, const std::vector<int>& v) {
    h5::write(g, name, v, {static_cast<hsize_t>(v.size())});
}
std::vector<unsigned char> flags(hid_t g, const std::string& name) {
    const std::vector<int> v = h5::read_ints(g, name);
    return {v.begin(), v.end()};
}
// Integers as doubles are exact below 2^53, which every count here is.
void put_long(hid_t g, const std::string& name, long v) {
    h5::set_attr(g, name, static_cast<double>(v));
}
long get_long(hid_t g, const std::string& name) {
    return static_cast<long>(h5::get_attr(g, name));
}

} // namespace

std::uint64_t body_hash(const std::vector<double>& radius, const std::vector<Vec3>& position,
                        const std::vector<Index>& first, const std::vector<Index>& second) {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a
    auto mix = [&](const void* p, size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (size_t k = 0; k < n; ++k) {
            h ^= b[k];
            h *= 1099511628211ull;
        }
    };
    mix(radius.data(), radius.size() * sizeof(double));
    for (const Vec3& p : position)
        mix(p.data(), 3 * sizeof(double));
    mix(first.data(), first.size() * sizeof(Index));
    mix(second.data(), second.size() * sizeof(Index));
    return h;
}

void save_checkpoint(const WearCheckpoint& c, const fs::path& file) {
    const fs::path tmp = file.string() + ".tmp" + std::to_string(getpid());
    {
        const H5Handle f = h5::create_file(tmp.string());
        h5::set_attr(f, "format", "abrade-checkpoint");
        h5::set_attr(f, "checkpoint_version", static_cast<double>(kVersion));
        h5::set_attr(f, "abrade_version", ABRADE_VERSION);
        h5::set_attr_u64(f, "body_hash", c.body_hash);
        h5::set_attr(f, "effects", c.effects.empty() ? std::string("-") : c.effects);
        h5::set_attr(f, "dt", c.dt);
        put_long(f, "step", c.step);
        h5::set_attr(f, "time", c.time);
        put_long(f, "next_output", c.next_output);

        const H5Handle e = h5::create_group(f, "elements");
        put(e, "position", c.x);
        put(e, "velocity", c.v);
        put(e, "angular_velocity", c.w);
        put(e, "force", c.f);
        put(e, "torque", c.torque);
        std::vector<double> q;
        for (const auto& r : c.q)
            q.insert(q.end(), {r.x(), r.y(), r.z(), r.w()});
        h5::write(e, "orientation", q, {static_cast<hsize_t>(c.q.size()), 4});
        put(e, "fixed", c.fixed);
        put(e, "third_body", c.third);
        put(e, "escaped", c.escaped);
        put(e, "intact_beams", c.intact);

        const H5Handle b = h5::create_group(f, "beams");
        put(b, "broken", c.broken);
        put(b, "break_time", c.break_time);
        put(b, "youngs_modulus", c.youngs_modulus);
        put(b, "strength", c.strength);

        const H5Handle k = h5::create_group(f, "contacts");
        put(k, "position_at_rebuild", c.x_at_rebuild);
        put_long(k, "rebuilds", c.rebuilds);

        const H5Handle t = h5::create_group(f, "thermal");
        put(t, "temperature", c.temperature);
        put(t, "power", c.power);
        h5::set_attr(t, "energy_in", c.energy_in);
        const thermal::CvodeStats& s = c.cvode;
        put(t, "cvode_stats",
            std::vector<double>{static_cast<double>(s.steps), static_cast<double>(s.rhs_evals),
                                static_cast<double>(s.linear_iterations),
                                static_cast<double>(s.preconditioner_setups),
                                static_cast<double>(s.error_test_failures),
                                static_cast<double>(s.nonlinear_failures),
                                static_cast<double>(s.jtimes_evals)});

        const H5Handle m = h5::create_group(f, "measures");
        h5::set_attr(m, "wear_volume", c.wear_volume);
        h5::set_attr(m, "onset", c.onset);
        h5::set_attr(m, "work", c.work);
        h5::set_attr(m, "max_height", c.max_height);
        h5::set_attr(m, "last_energy", c.last_energy);
        h5::set_attr(m, "peak", c.peak);
        put_long(m, "third_count", c.third_count);
        put_long(m, "broken_count", c.broken_count);
        put_long(m, "escaped_count", c.escaped_count);
        h5::set_attr(m, "escaped_energy", c.escaped_energy);
        h5::set_attr(m, "contact_energy_at_start", c.stored0);
        put_long(m, "conducting_contacts_max", c.conducting_contacts_max);
        put(m, "series", c.series.values());
        put_long(m, "series_columns", static_cast<long>(c.series.columns().size()));
        put(m, "vtk_times", c.vtk_times);
        H5Fflush(f, H5F_SCOPE_GLOBAL);
    }
    fs::rename(tmp, file);
}

WearCheckpoint load_checkpoint(const fs::path& file) {
    if (!fs::is_regular_file(file))
        throw InputError(file.string(), 0, "restart: no checkpoint file here");
    // Keep HDF5 from printing its own error stack for a file that is not HDF5.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    WearCheckpoint c;
    try {
        const H5Handle f = h5::open_file(file.string());
        if (!h5::exists(f, "elements") ||
            h5::get_attr_string(f, "format") != std::string("abrade-checkpoint"))
            throw InputError(file.string(), 0, "restart: not an abrade checkpoint");
        if (h5::get_attr(f, "checkpoint_version") != kVersion)
            throw InputError(file.string(), 0, "restart: checkpoint version not supported");
        c.body_hash = h5::get_attr_u64(f, "body_hash");
        c.effects = h5::get_attr_string(f, "effects");
        if (c.effects == "-") c.effects.clear();
        c.dt = h5::get_attr(f, "dt");
        c.step = get_long(f, "step");
        c.time = h5::get_attr(f, "time");
        c.next_output = get_long(f, "next_output");

        const H5Handle e = h5::open_group(f, "elements");
        c.x = vecs(h5::read_doubles(e, "position"));
        c.v = vecs(h5::read_doubles(e, "velocity"));
        c.w = vecs(h5::read_doubles(e, "angular_velocity"));
        c.f = vecs(h5::read_doubles(e, "force"));
        c.torque = vecs(h5::read_doubles(e, "torque"));
        const std::vector<double> q = h5::read_doubles(e, "orientation");
        for (size_t i = 0; i + 3 < q.size(); i += 4)
            c.q.emplace_back(q[i + 3], q[i], q[i + 1], q[i + 2]); // (w, x, y, z)
        c.fixed = flags(e, "fixed");
        c.third = flags(e, "third_body");
        c.escaped = flags(e, "escaped");
        c.intact = h5::read_ints(e, "intact_beams");

        const H5Handle b = h5::open_group(f, "beams");
        c.broken = flags(b, "broken");
        c.break_time = h5::read_doubles(b, "break_time");
        c.youngs_modulus = h5::read_doubles(b, "youngs_modulus");
        c.strength = h5::read_doubles(b, "strength");

        const H5Handle k = h5::open_group(f, "contacts");
        c.x_at_rebuild = vecs(h5::read_doubles(k, "position_at_rebuild"));
        c.rebuilds = get_long(k, "rebuilds");

        const H5Handle t = h5::open_group(f, "thermal");
        c.temperature = h5::read_doubles(t, "temperature");
        c.power = h5::read_doubles(t, "power");
        c.energy_in = h5::get_attr(t, "energy_in");
        const std::vector<double> s = h5::read_doubles(t, "cvode_stats");
        auto n = [&](size_t i) { return i < s.size() ? static_cast<long>(s[i]) : 0L; };
        c.cvode = {n(0), n(1), n(2), n(3), n(4), n(5), n(6)};

        const H5Handle m = h5::open_group(f, "measures");
        c.wear_volume = h5::get_attr(m, "wear_volume");
        c.onset = h5::get_attr(m, "onset");
        c.work = h5::get_attr(m, "work");
        c.max_height = h5::get_attr(m, "max_height");
        c.last_energy = h5::get_attr(m, "last_energy");
        c.peak = h5::get_attr(m, "peak");
        c.third_count = get_long(m, "third_count");
        c.broken_count = get_long(m, "broken_count");
        c.escaped_count = get_long(m, "escaped_count");
        c.escaped_energy = h5::get_attr(m, "escaped_energy");
        c.stored0 = h5::get_attr(m, "contact_energy_at_start");
        c.conducting_contacts_max = get_long(m, "conducting_contacts_max");
        c.series.set_values(h5::read_doubles(m, "series"));
        c.vtk_times = h5::read_doubles(m, "vtk_times");
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& err) {
        throw InputError(file.string(), 0,
                         std::string("restart: unreadable checkpoint (") + err.what() + ")");
    }
    return c;
}

} // namespace abrade::coupling
