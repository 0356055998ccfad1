#pragma once
// Where an imposed flux enters (effect flux): the elements of a boundary part
// within a strip |x| <= half_length (the paper's plane 2D contact, across the whole
// body) or a patch x^2 + y^2 <= radius^2, on the side that faces the workpiece
// (below the body's mid height), each with a conducting beam (a rattler of the
// packing could not pass the heat on). The region's area is shared over them in
// proportion to R_i^2.
#include "core/body.hpp"
#include "thermal/heat_sources.hpp"
#include "thermal/thermal_network.hpp"

#include <string>

namespace abrade::thermal {

struct FluxRegion {
    std::string part; ///< boundary part of the shape
    bool strip = true;
    double half_length = 17.5e-6, radius = 17.5e-6; ///< m
};

struct HeatedRegion {
    std::vector<Index> elements; ///< empty: no element lies in the region
    double area = 0.0;           ///< m2, the region's
    ImposedFlux source;
};

HeatedRegion heated_region(const core::Body& body, const ThermalNetwork& network,
                           const FluxRegion& region, double q);

} // namespace abrade::thermal
