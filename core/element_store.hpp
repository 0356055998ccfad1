#pragma once
// Geometry of the discrete elements, as structure of arrays. Only what every
// scene needs lives here; mechanics and thermal state are owned by their modules,
// so a scene that does not run them does not allocate them.
#include "core/types.hpp"

#include <vector>

namespace abrade::core {

struct ElementStore {
    std::vector<double> radius; ///< m
    std::vector<Vec3> position; ///< m, initial (reference) position of each element centre

    Index size() const { return static_cast<Index>(radius.size()); }
    double volume(Index i) const {
        const double r = radius[i];
        return 4.0 / 3.0 * kPi * r * r * r;
    }
};

} // namespace abrade::core
