#pragma once
// Basic aliases shared by every module. SI units everywhere inside the engine.
#include <Eigen/Core>
#include <cstdint>
#include <limits>

namespace abrade {

using Vec3 = Eigen::Vector3d;
using Index = std::int32_t;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kZeroCelsius = 273.15;

} // namespace abrade
