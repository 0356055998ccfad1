#include "viz/h5_handle.hpp"

#include <algorithm>

namespace abrade::viz::h5 {

namespace {
// A file that is not HDF5, is truncated or cannot be made is reported by the handle's
// exception: HDF5 is kept from printing its own error stack first.
void quiet() {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}
} // namespace

H5Handle create_file(const std::string& path) {
    quiet();
    return {H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
            "creating " + path};
}
H5Handle open_file(const std::string& path) {
    quiet();
    return {H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "opening " + path};
}
H5Handle create_group(hid_t parent, const std::string& name) {
    return {H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
            "creating group " + name};
}
H5Handle open_group(hid_t parent, const std::string& name) {
    return {H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, "opening group " + name};
}
bool exists(hid_t parent, const std::string& name) {
    return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> children(hid_t group) {
    std::vector<std::string> out;
    H5G_info_t info{};
    if (H5Gget_info(group, &info) < 0) throw std::runtime_error("HDF5: not a group");
    for (hsize_t k = 0; k < info.nlinks; ++k) {
        const ssize_t n =
            H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
        std::string name(static_cast<size_t>(std::max<ssize_t>(n, 0)) + 1, '\0');
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(),
                           H5P_DEFAULT);
        name.resize(static_cast<size_t>(std::max<ssize_t>(n, 0)));
        out.push_back(name);
    }
    return out;
}

namespace {
template <class T>
void write_any(hid_t parent, const std::string& name, const std::vector<T>& data,
               const std::vector<hsize_t>& dims, hid_t type, const std::string& unit) {
    const H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                         H5Sclose, "dataspace for " + name);
    const H5Handle set(
        H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        H5Dclose, "creating dataset " + name);
    if (!data.empty() && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
        throw std::runtime_error("HDF5: writing " + name + " failed");
    if (!unit.empty()) set_attr(set, "unit", unit);
}
template <class T> std::vector<T> read_any(hid_t parent, const std::string& name, hid_t type) {
    const H5Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose,
                       "opening dataset " + name);
    const H5Handle space(H5Dget_space(set), H5Sclose, "dataspace of " + name);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    std::vector<T> out(static_cast<size_t>(n));
    if (n > 0 && H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
        throw std::runtime_error("HDF5: reading " + name + " failed");
    return out;
}
} // namespace

void write(hid_t parent, const std::string& name, const std::vector<double>& data,
           const std::vector<hsize_t>& dims, const std::string& unit) {
    write_any(parent, name, data, dims, H5T_NATIVE_DOUBLE, unit);
}
void write(hid_t parent, const std::string& name, const std::vector<int>& data,
           const std::vector<hsize_t>& dims, const std::string& unit) {
    write_any(parent, name, data, dims, H5T_NATIVE_INT, unit);
}
void write(hid_t parent, const std::string& name, const std::vector<unsigned char>& data,
           const std::vector<hsize_t>& dims, const std::string& unit) {
    write_any(parent, name, data, dims, H5T_NATIVE_UCHAR, unit);
}
std::vector<double> read_doubles(hid_t parent, const std::string& name) {
    return read_any<double>(parent, name, H5T_NATIVE_DOUBLE);
}
std::vector<int> read_ints(hid_t parent, const std::string& name) {
    return read_any<int>(parent, name, H5T_NATIVE_INT);
}

void set_attr(hid_t obj, const std::string& name, double value) {
    const H5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    const H5Handle a(
        H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
        "attribute " + name);
    H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
}
void set_attr_u64(hid_t obj, const std::string& name, unsigned long long value) {
    const H5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    const H5Handle a(
        H5Acreate2(obj, name.c_str(), H5T_NATIVE_ULLONG, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
        "attribute " + name);
    H5Awrite(a, H5T_NATIVE_ULLONG, &value);
}
void set_attr(hid_t obj, const std::string& name, const std::string& value) {
    const H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    H5Tset_size(type, value.size() + 1);
    const H5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    const H5Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                     "attribute " + name);
    H5Awrite(a, type, value.c_str());
}
double get_attr(hid_t obj, const std::string& name) {
    const H5Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "attribute " + name);
    double v = 0;
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    return v;
}
unsigned long long get_attr_u64(hid_t obj, const std::string& name) {
    const H5Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "attribute " + name);
    unsigned long long v = 0;
    H5Aread(a, H5T_NATIVE_ULLONG, &v);
    return v;
}
std::string get_attr_string(hid_t obj, const std::string& name) {
    const H5Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "attribute " + name);
    const H5Handle type(H5Aget_type(a), H5Tclose, "attribute type");
    std::string s(H5Tget_size(type), '\0');
    H5Aread(a, type, s.data());
    s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
    return s;
}

} // namespace abrade::viz::h5
