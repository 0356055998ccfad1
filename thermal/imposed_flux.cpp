#include "thermal/imposed_flux.hpp"

#include <cmath>

namespace abrade::thermal {

HeatedRegion heated_region(const core::Body& body, const ThermalNetwork& network,
                           const FluxRegion& region, double q) {
    HeatedRegion out;
    const auto on_part = exposed_area(body, {region.part});
    const double half = region.half_length, a = region.radius;
    const auto& x = body.elements.position;
    double sum_r2 = 0.0;
    for (Index i = 0; i < body.elements.size(); ++i) {
        if (on_part[i] <= 0) continue;
        const bool in = region.strip ? std::abs(x[i].x()) <= half
                                     : x[i].x() * x[i].x() + x[i].y() * x[i].y() <= a * a;
        if (in && x[i].z() < 0.5 * body.shape.bbox_max().z() && network.connected(i)) {
            out.elements.push_back(i);
            sum_r2 += body.elements.radius[i] * body.elements.radius[i];
        }
    }
    if (out.elements.empty()) return out;
    const Vec3 ext = body.shape.bbox_max() - body.shape.bbox_min();
    out.area = region.strip ? 2 * half * ext.y() : kPi * a * a;
    std::vector<double> area(static_cast<size_t>(body.elements.size()), 0.0);
    for (const Index i : out.elements)
        area[i] = out.area * body.elements.radius[i] * body.elements.radius[i] / sum_r2;
    out.source = ImposedFlux{q, std::move(area)};
    return out;
}

} // namespace abrade::thermal
