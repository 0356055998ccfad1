#pragma once
// RAII for HDF5 identifiers: one owner, closed with the right H5*close.
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace abrade::viz {

class H5Handle {
  public:
    using Closer = herr_t (*)(hid_t);
    H5Handle() = default;
    H5Handle(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer) {
        if (id_ < 0) throw std::runtime_error("HDF5: " + what + " failed");
    }
    H5Handle(const H5Handle&) = delete;
    H5Handle& operator=(const H5Handle&) = delete;
    H5Handle(H5Handle&& o) noexcept : id_(std::exchange(o.id_, -1)), closer_(o.closer_) {}
    H5Handle& operator=(H5Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, -1);
            closer_ = o.closer_;
        }
        return *this;
    }
    ~H5Handle() { reset(); }
    hid_t get() const { return id_; }
    operator hid_t() const { return id_; }

  private:
    void reset() {
        if (id_ >= 0 && closer_) closer_(id_);
        id_ = -1;
    }
    hid_t id_ = -1;
    Closer closer_ = nullptr;
};

/// Small typed helpers over the C API.
namespace h5 {
H5Handle create_file(const std::string& path);
H5Handle open_file(const std::string& path);
H5Handle create_group(hid_t parent, const std::string& name);
H5Handle open_group(hid_t parent, const std::string& name);
bool exists(hid_t parent, const std::string& name);
/// Names of the links in a group, in name order.
std::vector<std::string> children(hid_t group);
void write(hid_t parent, const std::string& name, const std::vector<double>& data,
           const std::vector<hsize_t>& dims, const std::string& unit = "");
void write(hid_t parent, const std::string& name, const std::vector<int>& data,
           const std::vector<hsize_t>& dims, const std::string& unit = "");
void write(hid_t parent, const std::string& name, const std::vector<unsigned char>& data,
           const std::vector<hsize_t>& dims, const std::string& unit = "");
std::vector<double> read_doubles(hid_t parent, const std::string& name);
std::vector<int> read_ints(hid_t parent, const std::string& name);
void set_attr(hid_t obj, const std::string& name, double value);
void set_attr(hid_t obj, const std::string& name, const std::string& value);
void set_attr_u64(hid_t obj, const std::string& name, unsigned long long value);
double get_attr(hid_t obj, const std::string& name);
unsigned long long get_attr_u64(hid_t obj, const std::string& name);
std::string get_attr_string(hid_t obj, const std::string& name);
} // namespace h5

} // namespace abrade::viz
