#pragma once
// The cohesive beams as structure of arrays. Beam k joins elements i[k] < j[k].
#include "core/types.hpp"

#include <vector>

namespace abrade::core {

struct BeamStore {
    std::vector<Index> i;
    std::vector<Index> j;
    std::vector<double> length0; ///< m, free length = initial centre distance

    Index size() const { return static_cast<Index>(i.size()); }
};

} // namespace abrade::core
