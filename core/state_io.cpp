#include "core/state_io.hpp"

namespace abrade::core {

void StateWriter::vectors(const std::string& name, const std::vector<Vec3>& v) {
    std::vector<double> flat;
    flat.reserve(3 * v.size());
    for (const Vec3& p : v)
        flat.insert(flat.end(), {p.x(), p.y(), p.z()});
    reals(name, flat, 3);
}

std::vector<unsigned char> StateReader::flags(const std::string& name) const {
    const std::vector<int> v = ints(name);
    return {v.begin(), v.end()};
}

std::vector<Vec3> StateReader::vectors(const std::string& name) const {
    const std::vector<double> d = reals(name);
    std::vector<Vec3> out(d.size() / 3);
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
    return out;
}

} // namespace abrade::core
