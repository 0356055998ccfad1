#include "viz/h5_state.hpp"

#include "viz/h5_handle.hpp"

namespace abrade::viz {

void H5StateWriter::reals(const std::string& name, const std::vector<double>& v, int columns) {
    const auto c = static_cast<hsize_t>(columns);
    if (columns == 1)
        h5::write(g_, name, v, {static_cast<hsize_t>(v.size())});
    else
        h5::write(g_, name, v, {static_cast<hsize_t>(v.size()) / c, c});
}
void H5StateWriter::ints(const std::string& name, const std::vector<int>& v) {
    h5::write(g_, name, v, {static_cast<hsize_t>(v.size())});
}
void H5StateWriter::flags(const std::string& name, const std::vector<unsigned char>& v) {
    h5::write(g_, name, v, {static_cast<hsize_t>(v.size())});
}
void H5StateWriter::real(const std::string& name, double v) {
    h5::set_attr(g_, name, v);
}

std::vector<double> H5StateReader::reals(const std::string& name) const {
    return h5::read_doubles(g_, name);
}
std::vector<int> H5StateReader::ints(const std::string& name) const {
    return h5::read_ints(g_, name);
}
double H5StateReader::real(const std::string& name) const {
    return h5::get_attr(g_, name);
}

} // namespace abrade::viz
