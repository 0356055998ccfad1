#pragma once
// Pair friction's law eight lanes at a time in AVX-512 registers, lane by lane the
// operations of friction_lane (pair_friction_lanes.hpp) in its order, so its bits
// are the scalar lane's. The build leaves AVX-512 out (-mno-avx512f: GCC 12 warns
// falsely in Eigen's AVX-512 kernels), so only these functions are compiled for
// it, and the kernel takes them only where the processor has it
// (pair_friction_wide). Eight lanes transpose their inputs with eleven shuffles per
// three columns where four lanes take eight, and the divider and square root run
// eight lanes at once (what it gains: docs/speed.md). The law's lines repeat
// friction_block_regs's (pair_friction_avx2.hpp) in the wider registers: one
// template over both widths would carry the AVX-512 target into the AVX2 path,
// which must run where AVX-512 is missing.
#include "mechanics/pair_friction_lanes.hpp"

#if defined(__AVX2__)
#include "mechanics/beam_kernel_avx2.hpp"

#include <immintrin.h>

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl")
// GCC 12's AVX-512 intrinsics pass an undefined vector to their builtins
// (_mm512_undefined_pd), which its uninitialized-use warnings report once inlined.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace abrade::mechanics {
namespace avx512 {

struct V3 {
    __m512d x, y, z;
};

inline __m512d sub(__m512d a, __m512d b) {
    return _mm512_sub_pd(a, b);
}
inline __m512d add(__m512d a, __m512d b) {
    return _mm512_add_pd(a, b);
}
inline __m512d mul(__m512d a, __m512d b) {
    return _mm512_mul_pd(a, b);
}
inline __m512d neg(__m512d a) {
    return _mm512_xor_pd(a, _mm512_set1_pd(-0.0));
}
inline V3 cross(const V3& a, const V3& b) {
    return {sub(mul(a.y, b.z), mul(a.z, b.y)), sub(mul(a.z, b.x), mul(a.x, b.z)),
            sub(mul(a.x, b.y), mul(a.y, b.x))};
}
inline __m512d dot(const V3& a, const V3& b) {
    return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}

/// Two rows of four doubles, row 2h in the low half and 2h + 1 in the high one.
inline __m512d pair_of(__m256d lo, __m256d hi) {
    return _mm512_insertf64x4(_mm512_castpd256_pd512(lo), hi, 1);
}

/// Eight rows of four doubles (two to a register, pair_of) as their four columns.
struct Columns8 {
    __m512d c[4];
    explicit Columns8(const __m512d a[4]) {
        // From rows (2h, 2h + 1) and (2h + 2, 2h + 3): columns 0 and 1 of the four
        // rows, then columns 2 and 3.
        const __m512i first = _mm512_set_epi64(13, 9, 5, 1, 12, 8, 4, 0);
        const __m512i second = _mm512_set_epi64(15, 11, 7, 3, 14, 10, 6, 2);
        const __m512d t01 = _mm512_permutex2var_pd(a[0], first, a[1]);
        const __m512d t23 = _mm512_permutex2var_pd(a[2], first, a[3]);
        const __m512d u01 = _mm512_permutex2var_pd(a[0], second, a[1]);
        const __m512d u23 = _mm512_permutex2var_pd(a[2], second, a[3]);
        c[0] = _mm512_shuffle_f64x2(t01, t23, 0x44);
        c[1] = _mm512_shuffle_f64x2(t01, t23, 0xEE);
        c[2] = _mm512_shuffle_f64x2(u01, u23, 0x44);
        c[3] = _mm512_shuffle_f64x2(u01, u23, 0xEE);
    }
};

/// The Vec3s at p[0..7] as the vectors of their x, y and z (nothing read past
/// each one's z).
inline V3 columns(const double* const p[8]) {
    __m512d a[4];
    for (int h = 0; h < 4; ++h)
        a[h] = pair_of(_mm256_maskz_loadu_pd(7, p[2 * h]), _mm256_maskz_loadu_pd(7, p[2 * h + 1]));
    const Columns8 c(a);
    return {c.c[0], c.c[1], c.c[2]};
}

/// Three columns as eight rows [x y z _], lane k in row k.
inline void rows(const V3& c, __m256d out[8]) {
    const __m512d t01 = _mm512_shuffle_f64x2(c.x, c.y, 0x44); // x0-3 y0-3
    const __m512d t23 = _mm512_shuffle_f64x2(c.x, c.y, 0xEE); // x4-7 y4-7
    const __m512i i0 = _mm512_set_epi64(9, 9, 5, 1, 8, 8, 4, 0);
    const __m512i i1 = _mm512_set_epi64(11, 11, 7, 3, 10, 10, 6, 2);
    const __m512i i2 = _mm512_set_epi64(13, 13, 5, 1, 12, 12, 4, 0);
    const __m512i i3 = _mm512_set_epi64(15, 15, 7, 3, 14, 14, 6, 2);
    const __m512d a[4] = {
        _mm512_permutex2var_pd(t01, i0, c.z), _mm512_permutex2var_pd(t01, i1, c.z),
        _mm512_permutex2var_pd(t23, i2, c.z), _mm512_permutex2var_pd(t23, i3, c.z)};
    for (int h = 0; h < 4; ++h) {
        out[2 * h] = _mm512_castpd512_pd256(a[h]);
        out[2 * h + 1] = _mm512_extractf64x4_pd(a[h], 1);
    }
}

/// The block's outputs in registers: the columns of the eight lanes.
struct FrictionRegs {
    V3 normal, moment, n;
    __m512d gap, dist;
    unsigned touching; ///< bit k: lane k overlaps (lanes < count only)
};

} // namespace avx512

/// All lanes in registers (lanes past count repeat lane 0 and are not stored); the
/// stretches are written back, the rest returned.
[[gnu::always_inline]] inline avx512::FrictionRegs
friction_block8_regs(const FrictionRow& r, const FrictionLanes& l, const Vec3* x, const Vec3* v,
                     const Vec3* w, const double* radius) {
    using namespace avx512;
    const double *xi_p[8], *vi_p[8], *wi_p[8], *xj_p[8], *vj_p[8], *wj_p[8], *s_p[8];
    alignas(64) double ri_k[8], rj_k[8], mu_k[8];
    __m256d pc[8];
    for (int k = 0; k < 8; ++k) {
        const int from = k < l.count ? k : 0;
        const FrictionLane& p = l.lane[from];
        const Index i = p.i, j = p.j;
        xi_p[k] = x[i].data(), vi_p[k] = v[i].data(), wi_p[k] = w[i].data();
        xj_p[k] = x[j].data(), vj_p[k] = v[j].data(), wj_p[k] = w[j].data();
        s_p[k] = p.stretch->data();
        ri_k[k] = radius[i], rj_k[k] = radius[j], mu_k[k] = l.mu[from];
        pc[k] = _mm256_loadu_pd(&p.pair->reach);
    }
    const V3 xi = columns(xi_p), vi = columns(vi_p), wi = columns(wi_p);
    const V3 xj = columns(xj_p), vj = columns(vj_p), wj = columns(wj_p);
    const __m512d ri = _mm512_load_pd(ri_k), rj = _mm512_load_pd(rj_k);
    const __m512d mu = _mm512_load_pd(mu_k);
    // The eight pairs' constants, transposed.
    const __m512d pa[4] = {pair_of(pc[0], pc[1]), pair_of(pc[2], pc[3]), pair_of(pc[4], pc[5]),
                           pair_of(pc[6], pc[7])};
    const Columns8 q(pa);
    const __m512d reach = q.c[0], inv_rsum = q.c[1], damping = q.c[2], ct = q.c[3];
    const V3 st = columns(s_p);

    const V3 d = {sub(xj.x, xi.x), sub(xj.y, xi.y), sub(xj.z, xi.z)};
    const __m512d dist = _mm512_sqrt_pd(dot(d, d));
    const __m512d inv = _mm512_div_pd(_mm512_set1_pd(1.0), dist);
    const V3 n = {mul(d.x, inv), mul(d.y, inv), mul(d.z, inv)};
    const __m512d gap = sub(dist, reach);
    const V3 dv = {sub(vj.x, vi.x), sub(vj.y, vi.y), sub(vj.z, vi.z)};
    const __m512d vn = dot(dv, n);
    const __m512d fn = _mm512_max_pd(sub(neg(mul(_mm512_set1_pd(r.kn), gap)), mul(damping, vn)),
                                     _mm512_setzero_pd());
    const __m512d a = mul(dist, inv_rsum);
    const __m512d ai = mul(a, ri), aj = mul(a, rj);
    const V3 u = {add(mul(ai, wi.x), mul(aj, wj.x)), add(mul(ai, wi.y), mul(aj, wj.y)),
                  add(mul(ai, wi.z), mul(aj, wj.z))};
    const V3 c = cross(u, n);
    const V3 vc = {sub(dv.x, c.x), sub(dv.y, c.y), sub(dv.z, c.z)};
    const __m512d vcn = dot(vc, n);
    const V3 vt = {sub(vc.x, mul(vcn, n.x)), sub(vc.y, mul(vcn, n.y)), sub(vc.z, mul(vcn, n.z))};
    const __m512d sn = dot(st, n);
    const __m512d dt = _mm512_set1_pd(r.dt), kt = _mm512_set1_pd(r.kt);
    V3 sv = {add(sub(st.x, mul(sn, n.x)), mul(dt, vt.x)),
             add(sub(st.y, mul(sn, n.y)), mul(dt, vt.y)),
             add(sub(st.z, mul(sn, n.z)), mul(dt, vt.z))};
    V3 f = {add(mul(kt, sv.x), mul(ct, vt.x)), add(mul(kt, sv.y), mul(ct, vt.y)),
            add(mul(kt, sv.z), mul(ct, vt.z))};
    const __m512d size2 = dot(f, f);
    const __m512d limit = mul(mu, fn);
    const __mmask8 touching = _mm512_cmp_pd_mask(gap, _mm512_setzero_pd(), _CMP_LT_OQ);
    const __mmask8 slip = _mm512_mask_cmp_pd_mask(touching, size2, mul(limit, limit), _CMP_GT_OQ);
    if (slip) {
        const __m512d scale = _mm512_div_pd(limit, _mm512_sqrt_pd(size2));
        const V3 fs = {mul(f.x, scale), mul(f.y, scale), mul(f.z, scale)};
        const __m512d inv_kt = _mm512_set1_pd(r.inv_kt);
        const V3 ss = {mul(sub(fs.x, mul(ct, vt.x)), inv_kt), mul(sub(fs.y, mul(ct, vt.y)), inv_kt),
                       mul(sub(fs.z, mul(ct, vt.z)), inv_kt)};
        f = {_mm512_mask_blend_pd(slip, f.x, fs.x), _mm512_mask_blend_pd(slip, f.y, fs.y),
             _mm512_mask_blend_pd(slip, f.z, fs.z)};
        sv = {_mm512_mask_blend_pd(slip, sv.x, ss.x), _mm512_mask_blend_pd(slip, sv.y, ss.y),
              _mm512_mask_blend_pd(slip, sv.z, ss.z)};
    }
    // A pair apart lets go of its spring (+0, as the four-lane path's mask gives).
    sv = {_mm512_maskz_mov_pd(touching, sv.x), _mm512_maskz_mov_pd(touching, sv.y),
          _mm512_maskz_mov_pd(touching, sv.z)};
    __m256d back[8];
    rows(sv, back);
    for (int k = 0; k < l.count; ++k)
        _mm256_mask_storeu_pd(l.lane[k].stretch->data(), 7, back[k]);
    const V3 m = cross(n, f);
    return {{sub(mul(fn, n.x), f.x), sub(mul(fn, n.y), f.y), sub(mul(fn, n.z), f.z)},
            {mul(a, m.x), mul(a, m.y), mul(a, m.z)},
            n,
            gap,
            dist,
            static_cast<unsigned>(touching) & ((1u << l.count) - 1u)};
}

/// friction_block8_regs stored as FrictionOut.
inline void friction_block_avx512(const FrictionRow& r, const FrictionLanes& l, const Vec3* x,
                                  const Vec3* v, const Vec3* w, const double* radius,
                                  FrictionOut& out) {
    const avx512::FrictionRegs g = friction_block8_regs(r, l, x, v, w, radius);
    _mm512_store_pd(out.normal[0], g.normal.x);
    _mm512_store_pd(out.normal[1], g.normal.y);
    _mm512_store_pd(out.normal[2], g.normal.z);
    _mm512_store_pd(out.moment[0], g.moment.x);
    _mm512_store_pd(out.moment[1], g.moment.y);
    _mm512_store_pd(out.moment[2], g.moment.z);
    _mm512_store_pd(out.n[0], g.n.x);
    _mm512_store_pd(out.n[1], g.n.y);
    _mm512_store_pd(out.n[2], g.n.z);
    _mm512_store_pd(out.gap, g.gap);
    _mm512_store_pd(out.dist, g.dist);
    out.touching = g.touching;
}

/// The block's forces added to its elements' sums f (per element) and torque
/// (avx2::add_rows).
inline void friction_add_avx512(const FrictionRow& r, const FrictionLanes& l, const Vec3* x,
                                const Vec3* v, const Vec3* w, const double* radius, Vec3* f,
                                Vec3* torque) {
    const avx512::FrictionRegs g = friction_block8_regs(r, l, x, v, w, radius);
    if (!g.touching) return;
    __m256d normal[8], moment[8];
    avx512::rows(g.normal, normal);
    avx512::rows(g.moment, moment);
    avx2::add_rows(l, 0, l.count, g.touching, normal, moment, radius, f, torque);
}

} // namespace abrade::mechanics

#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif
