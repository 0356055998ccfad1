#pragma once
// core::StateWriter and StateReader over one HDF5 group: arrays are datasets
// ([n] or [n, columns]), single numbers attributes of the group.
#include "core/state_io.hpp"

#include <hdf5.h>

namespace abrade::viz {

class H5StateWriter final : public core::StateWriter {
  public:
    explicit H5StateWriter(hid_t group) : g_(group) {}
    void reals(const std::string& name, const std::vector<double>& v, int columns = 1) override;
    void ints(const std::string& name, const std::vector<int>& v) override;
    void flags(const std::string& name, const std::vector<unsigned char>& v) override;
    void real(const std::string& name, double v) override;

  private:
    hid_t g_;
};

class H5StateReader final : public core::StateReader {
  public:
    explicit H5StateReader(hid_t group) : g_(group) {}
    std::vector<double> reals(const std::string& name) const override;
    std::vector<int> ints(const std::string& name) const override;
    double real(const std::string& name) const override;

  private:
    hid_t g_;
};

} // namespace abrade::viz
