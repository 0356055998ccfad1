#pragma once
// How an owner of scene state saves and restores it (a checkpoint): one interface
// that every owner writes through and viz implements over HDF5
// (viz/h5_state.hpp), so no room but viz knows the file format and no owner's
// state is written out anywhere but in its own save and restore.
#include "core/types.hpp"

#include <string>
#include <vector>

namespace abrade::core {

class StateWriter {
  public:
    virtual ~StateWriter() = default;
    /// An array of `columns` values per row.
    virtual void reals(const std::string& name, const std::vector<double>& v, int columns = 1) = 0;
    virtual void ints(const std::string& name, const std::vector<int>& v) = 0;
    virtual void flags(const std::string& name, const std::vector<unsigned char>& v) = 0;
    /// A single number.
    virtual void real(const std::string& name, double v) = 0;

    void vectors(const std::string& name, const std::vector<Vec3>& v);
    /// Counts are kept as doubles, exact below 2^53, which every count here is.
    void count(const std::string& name, long v) { real(name, static_cast<double>(v)); }
};

/// Reads what a StateWriter wrote; throws std::runtime_error when a name is missing.
class StateReader {
  public:
    virtual ~StateReader() = default;
    virtual std::vector<double> reals(const std::string& name) const = 0;
    virtual std::vector<int> ints(const std::string& name) const = 0;
    virtual double real(const std::string& name) const = 0;

    std::vector<unsigned char> flags(const std::string& name) const;
    std::vector<Vec3> vectors(const std::string& name) const;
    long count(const std::string& name) const { return static_cast<long>(real(name)); }
};

/// An owner of state: its own group in the checkpoint.
class StateOwner {
  public:
    virtual ~StateOwner() = default;
    /// Name of its group in the checkpoint, e.g. "beams".
    virtual std::string state_group() const = 0;
    virtual void save(StateWriter& out) const = 0;
    /// Throws std::runtime_error when what it reads does not fit this scene.
    virtual void restore(const StateReader& in) = 0;
};

} // namespace abrade::core
