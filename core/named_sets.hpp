#pragma once
// Named element sets (pressure_surface, bottom_zone, contact_layer, ...), kept as
// sorted index lists. Membership flags for output are derived on demand.
#include "core/types.hpp"

#include <map>
#include <string>
#include <vector>

namespace abrade::core {

class NamedSets {
  public:
    void set(const std::string& name, std::vector<Index> members);
    bool has(const std::string& name) const { return sets_.count(name) > 0; }
    const std::vector<Index>& get(const std::string& name) const;
    std::vector<std::string> names() const;
    /// 1 for members, 0 otherwise, for n elements.
    std::vector<unsigned char> flags(const std::string& name, Index n) const;

  private:
    std::map<std::string, std::vector<Index>> sets_;
};

} // namespace abrade::core
