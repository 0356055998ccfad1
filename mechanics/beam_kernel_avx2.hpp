#pragma once
// The beam kernel four beams at a time with AVX2. Lane by lane it performs the
// operations of kinematics() and stress() in cohesive_beams.cpp, in the same order
// (Eigen's: x^2 + y^2 first in a norm, its quaternion product and q * v), so its
// results are bit for bit those of the scalar path; test
// BeamClosedForm.FourAtATimeMatchesOneAtATimeBitForBit checks it.
#if defined(__AVX2__)
#include <immintrin.h>

namespace abrade::mechanics::avx2 {

struct V3 {
    __m256d x, y, z;
};

inline __m256d sub(__m256d a, __m256d b) {
    return _mm256_sub_pd(a, b);
}
inline __m256d add(__m256d a, __m256d b) {
    return _mm256_add_pd(a, b);
}
inline __m256d mul(__m256d a, __m256d b) {
    return _mm256_mul_pd(a, b);
}
inline __m256d div(__m256d a, __m256d b) {
    return _mm256_div_pd(a, b);
}
inline __m256d neg(__m256d a) {
    return _mm256_xor_pd(a, _mm256_set1_pd(-0.0));
}

inline V3 cross(const V3& a, const V3& b) {
    return {sub(mul(a.y, b.z), mul(a.z, b.y)), sub(mul(a.z, b.x), mul(a.x, b.z)),
            sub(mul(a.x, b.y), mul(a.y, b.x))};
}
inline __m256d dot(const V3& a, const V3& b) {
    return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}
/// Eigen's q * v: uv = 2 (q.vec x v); v + w uv + q.vec x uv.
inline V3 rotate(const V3& qv, __m256d qw, const V3& v) {
    V3 uv = cross(qv, v);
    uv = {add(uv.x, uv.x), add(uv.y, uv.y), add(uv.z, uv.z)};
    const V3 c = cross(qv, uv);
    return {add(add(v.x, mul(qw, uv.x)), c.x), add(add(v.y, mul(qw, uv.y)), c.y),
            add(add(v.z, mul(qw, uv.z)), c.z)};
}

/// x, y, z of a Vec3 and z again in the fourth lane (not to be used), without
/// reading past it. (Masked loads and stores are slow on some cores; a zeroed
/// fourth lane made GCC move registers with an encoding of vmovq that Valgrind
/// 3.19 cannot run.)
inline __m256d load3(const double* p) {
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_loaddup_pd(p + 2), 1);
}
inline void store3(double* p, __m256d a) {
    _mm_storeu_pd(p, _mm256_castpd256_pd128(a));
    _mm_store_sd(p + 2, _mm256_extractf128_pd(a, 1));
}

/// Rows r[0..3] of four doubles as columns: c[k] holds r[0][k] .. r[3][k]. (Loads
/// and shuffles: on the AMD Zen 5 this runs on, the gathers they replace took
/// 70 % of the beam kernel.)
struct Columns {
    __m256d c[4];
    Columns(__m256d r0, __m256d r1, __m256d r2, __m256d r3) {
        const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
        const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
        c[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
        c[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
        c[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
        c[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
    }
};

/// All-ones in lanes x, y, z where held (the fourth lane as z): a blend keeps what
/// a held degree of freedom had.
inline __m256d held_lanes(bool x, bool y, bool z) {
    const auto lane = [](bool b) { return -static_cast<long long>(b); };
    return _mm256_castsi256_pd(_mm256_set_epi64x(lane(z), lane(z), lane(y), lane(x)));
}

} // namespace abrade::mechanics::avx2
#endif
