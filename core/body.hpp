#pragma once
// A generated body: its elements, its beams, its named sets and how it was packed.
#include "core/beam_store.hpp"
#include "core/element_store.hpp"
#include "core/named_sets.hpp"
#include "core/shape.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace abrade::core {

/// What the packer reports about the packing it made.
struct PackingReport {
    Index n_elements = 0;
    Index n_beams = 0;
    double mean_radius = 0.0;          ///< m, measured over the drawn radii
    double packing_fraction = 0.0;     ///< sum of element volumes / shape volume
    double packing_fraction_net = 0.0; ///< same, minus the lens volumes of overlapping pairs
    double mean_coordination = 0.0;    ///< 2 * beams / elements
    double max_overlap = 0.0;          ///< largest (r_i + r_j - d) / min(r_i, r_j) over pairs
    double mean_overlap = 0.0;         ///< same, averaged over beams
    int iterations = 0;                ///< relaxation iterations
    double residual_force = 0.0;       ///< largest out-of-balance force at the end (units of k R)
    double wall_s = 0.0;
};

struct Body {
    Shape shape;
    ElementStore elements;
    BeamStore beams;
    NamedSets sets;
    PackingReport report;
    std::uint64_t fingerprint = 0; ///< hash of the generation parameters, for body files
};

/// Each element's share of the shape's volume, in proportion to its own volume (the
/// pores shared out as the heat capacities share them): what a virial stress divides by.
inline std::vector<double> volume_shares(const Body& b) {
    double all = 0.0;
    for (Index i = 0; i < b.elements.size(); ++i)
        all += b.elements.volume(i);
    std::vector<double> v(static_cast<size_t>(b.elements.size()));
    for (Index i = 0; i < b.elements.size(); ++i)
        v[static_cast<size_t>(i)] = b.shape.volume() * b.elements.volume(i) / all;
    return v;
}

} // namespace abrade::core
