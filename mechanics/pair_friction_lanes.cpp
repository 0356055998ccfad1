#include "mechanics/pair_friction_lanes.hpp"

#include <atomic>
#include <cstdlib>
#include <string_view>

namespace abrade::mechanics {
namespace {

bool processor_has_avx512() {
#if defined(__AVX2__) && defined(__GNUC__)
    // Valgrind's processor reports no AVX-512, so a run under it takes four lanes.
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl");
#else
    return false;
#endif
}

std::atomic<bool>& wide_flag() {
    static std::atomic<bool> wide = [] {
        const char* lanes = std::getenv("ABRADE_PAIR_LANES");
        return processor_has_avx512() && !(lanes && std::string_view(lanes) == "4");
    }();
    return wide;
}

} // namespace

bool pair_friction_wide() {
    return wide_flag().load(std::memory_order_relaxed);
}

bool set_pair_friction_wide(bool wide) {
    const bool can = wide && processor_has_avx512();
    wide_flag().store(can, std::memory_order_relaxed);
    return can;
}

} // namespace abrade::mechanics
