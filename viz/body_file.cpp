#include "viz/body_file.hpp"

#include "viz/h5_handle.hpp"

#include <unistd.h>

namespace abrade::viz {

void save_body(const core::Body& body, const std::filesystem::path& file) {
    // A temporary name of this process's own, then an atomic rename: runs that share
    // a body file never see half of one.
    const auto tmp = file.string() + ".tmp" + std::to_string(getpid());
    {
        const H5Handle f = h5::create_file(tmp);
        const auto& e = body.elements;
        const auto n = static_cast<hsize_t>(e.size());
        std::vector<double> pos(3 * n);
        for (hsize_t i = 0; i < n; ++i)
            for (int a = 0; a < 3; ++a)
                pos[3 * i + a] = e.position[i][a];
        h5::write(f, "radius", e.radius, {n}, "m");
        h5::write(f, "position", pos, {n, 3}, "m");
        const auto nb = static_cast<hsize_t>(body.beams.size());
        h5::write(f, "beam_i", std::vector<int>(body.beams.i.begin(), body.beams.i.end()), {nb});
        h5::write(f, "beam_j", std::vector<int>(body.beams.j.begin(), body.beams.j.end()), {nb});
        h5::write(f, "beam_length0", body.beams.length0, {nb}, "m");
        h5::set_attr_u64(f, "fingerprint", body.fingerprint);
        h5::set_attr(f, "shape", core::to_string(body.shape.kind));
        const auto& r = body.report;
        h5::set_attr(f, "iterations", r.iterations);
        h5::set_attr(f, "residual_force", r.residual_force);
        h5::set_attr(f, "pack_wall_s", r.wall_s);
    }
    std::filesystem::rename(tmp, file);
}

std::optional<core::Body> load_body(const std::filesystem::path& file, std::uint64_t fp) {
    if (!std::filesystem::exists(file)) return std::nullopt;
    const H5Handle f = h5::open_file(file.string());
    if (h5::get_attr_u64(f, "fingerprint") != fp) return std::nullopt;
    core::Body body;
    body.fingerprint = fp;
    body.elements.radius = h5::read_doubles(f, "radius");
    const auto pos = h5::read_doubles(f, "position");
    body.elements.position.resize(body.elements.radius.size());
    for (size_t i = 0; i < body.elements.radius.size(); ++i)
        body.elements.position[i] = Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    const auto bi = h5::read_ints(f, "beam_i"), bj = h5::read_ints(f, "beam_j");
    body.beams.i.assign(bi.begin(), bi.end());
    body.beams.j.assign(bj.begin(), bj.end());
    body.beams.length0 = h5::read_doubles(f, "beam_length0");
    // A file damaged past its header must not index out of the body.
    const size_t n = body.elements.radius.size();
    if (pos.size() != 3 * n) throw std::runtime_error("its positions do not match its radii");
    if (bj.size() != bi.size() || body.beams.length0.size() != bi.size())
        throw std::runtime_error("its beams' ends and lengths differ in number");
    for (size_t i = 0; i < n; ++i)
        if (!(body.elements.radius[i] > 0) || !body.elements.position[i].allFinite())
            throw std::runtime_error("element " + std::to_string(i) +
                                     " has no positive radius or a non-finite position");
    for (size_t k = 0; k < bi.size(); ++k)
        if (bi[k] < 0 || bj[k] <= bi[k] || static_cast<size_t>(bj[k]) >= n ||
            !(body.beams.length0[k] > 0))
            throw std::runtime_error("beam " + std::to_string(k) + " does not join two of its " +
                                     std::to_string(n) + " elements");
    body.report.iterations = static_cast<int>(h5::get_attr(f, "iterations"));
    body.report.residual_force = h5::get_attr(f, "residual_force");
    body.report.wall_s = h5::get_attr(f, "pack_wall_s");
    return body;
}

} // namespace abrade::viz
