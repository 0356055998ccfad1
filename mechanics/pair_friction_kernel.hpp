#pragma once
// Pair friction's law on a block of up to eight pairs, the fastest way the build
// and the processor allow: eight lanes with AVX-512, four at a time with AVX2, or
// one at a time (the reference: pair_friction_lanes.hpp). All give the same bits.
#include "mechanics/pair_friction_avx2.hpp"
#include "mechanics/pair_friction_avx512.hpp"
#include "mechanics/pair_friction_lanes.hpp"

namespace abrade::mechanics {

/// The block the fastest way this build and processor have.
[[gnu::always_inline]] inline void friction_block(const FrictionRow& r, const FrictionLanes& l,
                                                  const Vec3* x, const Vec3* v, const Vec3* w,
                                                  const double* radius, FrictionOut& out) {
#if defined(__AVX2__)
    if (pair_friction_wide())
        friction_block_avx512(r, l, x, v, w, radius, out);
    else
        friction_block_avx2(r, l, x, v, w, radius, out);
#else
    friction_block_scalar(r, l, x, v, w, radius, out);
#endif
}

} // namespace abrade::mechanics
