#pragma once
// Basic aliases shared by every module. SI units everywhere inside the engine.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace abrade {

using Vec3 = Eigen::Vector3d;
using Index = std::int32_t;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kZeroCelsius = 273.15;

/// Bytes an array holds (its capacity), for the memory figures.
template <class T> std::size_t capacity_bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

} // namespace abrade
