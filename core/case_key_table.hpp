#pragma once
// Building the key table (case_keys.cpp): the scene's named tables ([set.NAME],
// [condition.NAME], [measure.NAME], [plane.NAME], [damping], [initial]) are listed in
// case_keys_scene.cpp, the rest in case_keys.cpp.
#include "core/case_keys.hpp"

namespace abrade::core {

inline constexpr double kBigKey = 1e308;
/// Absolute zero in degC (core/types.hpp's kZeroCelsius; not included: the case
/// reader's fuzzer builds without Eigen).
inline constexpr double kAbsoluteZeroC = -273.15;

struct KeyTable {
    std::vector<KeySpec> keys;
    /// Adds a key; returns it, to set a range or choices on.
    KeySpec& add(std::string path, KeyType type, std::string unit, std::string def,
                 std::string doc) {
        KeySpec s;
        s.path = std::move(path);
        s.type = type;
        s.unit = std::move(unit);
        s.default_value = std::move(def);
        s.doc = std::move(doc);
        if (s.unit == "degC") { // no temperature below absolute zero
            s.min = kAbsoluteZeroC;
            s.min_exclusive = true;
        }
        return keys.emplace_back(std::move(s));
    }
};

inline void positive(KeySpec& s) {
    s.min = 0;
    s.min_exclusive = true;
}
inline void range(KeySpec& s, double lo, double hi) {
    s.min = lo;
    s.max = hi;
}

void add_scene_keys(KeyTable& t);

} // namespace abrade::core
