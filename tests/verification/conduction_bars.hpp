#pragma once
// What the conduction tests share: alumina at constant properties (K = 37 W/mK),
// bars packed at exactly the nominal solid fraction, and the published thermal
// radius. With a fixed mean radius the random draw alone moves a bar's fraction by
// about 0.6 % and its K by 2-3 %; a target count scales the drawn radii instead.
#include "core/case_keys.hpp"
#include "core/packing.hpp"
#include "thermal/thermal_network.hpp"

#include <cstdint>
#include <string>

namespace abrade::test {

inline constexpr double kRoomTemperature = 293.15, kAluminaK = 37.0;

inline thermal::Material constant_alumina() {
    thermal::Material m;
    m.conductivity = thermal::PropertyTable({kRoomTemperature}, {kAluminaK});
    m.heat_capacity = thermal::PropertyTable({kRoomTemperature}, {780.0});
    return m;
}

/// A box, long along z, of 3 um mean radius at the nominal fraction.
inline core::Body conduction_bar(const Vec3& size, std::uint64_t seed) {
    core::PackingParams p;
    p.shape.kind = core::ShapeKind::Box;
    p.shape.size = size;
    p.target_count = core::count_for_mean_radius(p.shape, 3e-6, p.dispersion, p.packing_fraction);
    p.seed = seed;
    return core::pack(p);
}

/// The default of thermal.radius_ratio (ThermalCalibration.RadiusFromBulkBars checks it).
inline double published_thermal_radius() {
    return std::stod(core::find_key("thermal.radius_ratio")->default_value);
}

} // namespace abrade::test
