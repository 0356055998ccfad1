#pragma once
// Element -> beam incidence in compressed rows: the beams of each element in
// increasing beam index. Kernels that compute per beam and then gather per element
// use it to sum in a fixed order, whatever the thread count.
#include "core/beam_store.hpp"

#include <vector>

namespace abrade::core {

struct Incidence {
    std::vector<Index> offset; ///< size n + 1
    std::vector<Index> beam;
};

inline Incidence build_incidence(const std::vector<Index>& first, const std::vector<Index>& second,
                                 Index n_elements) {
    Incidence inc;
    inc.offset.assign(static_cast<size_t>(n_elements) + 1, 0);
    for (size_t k = 0; k < first.size(); ++k) {
        ++inc.offset[first[k] + 1];
        ++inc.offset[second[k] + 1];
    }
    for (Index e = 0; e < n_elements; ++e)
        inc.offset[e + 1] += inc.offset[e];
    inc.beam.resize(2 * first.size());
    std::vector<Index> fill(inc.offset.begin(), inc.offset.end() - 1);
    for (size_t k = 0; k < first.size(); ++k) {
        inc.beam[fill[first[k]]++] = static_cast<Index>(k);
        inc.beam[fill[second[k]]++] = static_cast<Index>(k);
    }
    return inc;
}

} // namespace abrade::core
