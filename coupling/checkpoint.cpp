#include "coupling/checkpoint.hpp"

#include "core/errors.hpp"
#include "coupling/scene.hpp"
#include "viz/h5_handle.hpp"
#include "viz/h5_state.hpp"

#include <unistd.h>

#include <sstream>

namespace abrade::coupling {

namespace fs = std::filesystem;
using viz::H5Handle;
namespace h5 = viz::h5;

namespace {

constexpr int kVersion = 2; // 2: one group per owner of state

// A hash of the body's elements and beams (radii, positions, ends), so a checkpoint
// is only applied to the body it was written for.
std::uint64_t body_hash(const core::Body& body) {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a
    auto mix = [&](const void* p, size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (size_t k = 0; k < n; ++k) {
            h ^= b[k];
            h *= 1099511628211ull;
        }
    };
    const auto& e = body.elements;
    mix(e.radius.data(), e.radius.size() * sizeof(double));
    for (const Vec3& p : e.position)
        mix(p.data(), 3 * sizeof(double));
    mix(body.beams.i.data(), body.beams.i.size() * sizeof(Index));
    mix(body.beams.j.data(), body.beams.j.size() * sizeof(Index));
    return h;
}

} // namespace

CheckpointHeader read_checkpoint_header(const fs::path& file) {
    if (!fs::is_regular_file(file))
        throw InputError(file.string(), 0, "restart: no checkpoint file here");
    CheckpointHeader k;
    try {
        const H5Handle f = h5::open_file(file.string());
        if (h5::get_attr_string(f, "format") != std::string("abrade-checkpoint"))
            throw InputError(file.string(), 0, "restart: not an abrade checkpoint");
        if (h5::get_attr(f, "checkpoint_version") != kVersion)
            throw InputError(file.string(), 0, "restart: checkpoint version not supported");
        k.body_hash = h5::get_attr_u64(f, "body_hash");
        k.effects = h5::get_attr_string(f, "effects");
        if (k.effects == "-") k.effects.clear();
        k.dt = h5::get_attr(f, "dt");
        k.step = static_cast<long>(h5::get_attr(f, "step"));
        k.time = h5::get_attr(f, "time");
        k.next_output = static_cast<long>(h5::get_attr(f, "next_output"));
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& err) {
        throw InputError(file.string(), 0,
                         std::string("restart: unreadable checkpoint (") + err.what() + ")");
    }
    return k;
}

void save_checkpoint(Scene& s, const fs::path& file) {
    const fs::path tmp = file.string() + ".tmp" + std::to_string(getpid());
    {
        const H5Handle f = h5::create_file(tmp.string());
        h5::set_attr(f, "format", "abrade-checkpoint");
        h5::set_attr(f, "checkpoint_version", static_cast<double>(kVersion));
        h5::set_attr(f, "abrade_version", ABRADE_VERSION);
        h5::set_attr_u64(f, "body_hash", body_hash(s.body));
        const std::string effects = s.joined_effects();
        h5::set_attr(f, "effects", effects.empty() ? std::string("-") : effects);
        h5::set_attr(f, "dt", s.dt);
        h5::set_attr(f, "step", static_cast<double>(s.step));
        h5::set_attr(f, "time", s.time_of(s.step));
        h5::set_attr(f, "next_output", static_cast<double>(s.next_output));
        for (const core::StateOwner* owner : s.owners()) {
            const H5Handle g = h5::create_group(f, owner->state_group());
            viz::H5StateWriter out(g);
            owner->save(out);
        }
        H5Fflush(f, H5F_SCOPE_GLOBAL);
    }
    fs::rename(tmp, file);
}

void restore_checkpoint(Scene& s, const fs::path& from) {
    auto refuse = [&](const std::string& why) { throw InputError(from.string(), 0, why); };
    const CheckpointHeader k = read_checkpoint_header(from);
    if (k.body_hash != body_hash(s.body))
        refuse("restart: the checkpoint was written for another body (packing keys differ)");
    const std::string effects = s.joined_effects();
    if (k.effects != effects)
        refuse("restart: the checkpoint's effects [" + k.effects + "] differ from the case's [" +
               effects + "]");
    if (k.dt != s.dt) {
        std::ostringstream os;
        os.precision(17);
        os << "restart: the checkpoint's time step " << k.dt << " s differs from the case's "
           << s.dt
           << " s (keep run.dt / run.dt_factor, and with micro.mass_scaling = \"wave\" "
              "micro.contact_time, which follows run.t_end unless given)";
        refuse(os.str());
    }
    if (k.step > s.n_steps) refuse("restart: the checkpoint is past run.t_end");
    try {
        const H5Handle f = h5::open_file(from.string());
        for (core::StateOwner* owner : s.owners()) {
            if (!h5::exists(f, owner->state_group()))
                refuse("restart: the checkpoint has no " + owner->state_group() + " state");
            const H5Handle g = h5::open_group(f, owner->state_group());
            owner->restore(viz::H5StateReader(g));
        }
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& err) {
        refuse(err.what());
    }
    s.step = k.step;
    s.next_output = k.next_output;
    s.restarted_from = fs::absolute(from).string();
    s.restart_step = k.step;
}

} // namespace abrade::coupling
