#pragma once
// Pair friction's law four lanes at a time in AVX2 registers, lane by lane the
// operations of friction_lane (pair_friction_lanes.hpp) in its order.
#include "mechanics/pair_friction_lanes.hpp"

#if defined(__AVX2__)
#include "mechanics/beam_kernel_avx2.hpp"

#include <immintrin.h>

namespace abrade::mechanics {

namespace avx2 {
/// Four rows [x y z _] as the vectors of their x, y and z.
inline V3 columns(__m256d r0, __m256d r1, __m256d r2, __m256d r3) {
    const Columns c(r0, r1, r2, r3);
    return {c.c[0], c.c[1], c.c[2]};
}
} // namespace avx2

namespace avx2 {
/// FrictionOut in registers: the columns of the four lanes.
struct FrictionRegs {
    V3 normal, moment, n;
    __m256d gap, dist;
    unsigned touching; ///< bit k: lane k overlaps (lanes < count only)
};
/// Three columns as four rows [x y z 0], lane k in row k.
inline void rows(const V3& c, __m256d out[4]) {
    const Columns r(c.x, c.y, c.z, _mm256_setzero_pd());
    for (int k = 0; k < 4; ++k)
        out[k] = r.c[k];
}
} // namespace avx2

/// Lanes base .. base + 3 in vector registers (lanes past count repeat lane base
/// and are not stored); the stretches are written back, the rest returned (bit k
/// of touching for lane base + k).
[[gnu::always_inline]] inline avx2::FrictionRegs
friction_block_regs(const FrictionRow& r, const FrictionLanes& l, int base, const Vec3* x,
                    const Vec3* v, const Vec3* w, const double* radius) {
    using namespace avx2;
    const int count = std::min(4, l.count - base);
    Index i[4], j[4];
    const FrictionPair* q[4];
    Vec3* s[4];
    double mu_k[4];
    for (int k = 0; k < 4; ++k) {
        const int from = base + (k < count ? k : 0);
        i[k] = l.lane[from].i;
        j[k] = l.lane[from].j;
        q[k] = l.lane[from].pair;
        s[k] = l.lane[from].stretch;
        mu_k[k] = l.mu[from];
    }
    const auto column = [](const Vec3* a, const Index* e) {
        return columns(load3(a[e[0]].data()), load3(a[e[1]].data()), load3(a[e[2]].data()),
                       load3(a[e[3]].data()));
    };
    const V3 xi = column(x, i), vi = column(v, i), wi = column(w, i);
    const V3 xj = column(x, j), vj = column(v, j), wj = column(w, j);
    const __m256d ri = _mm256_set_pd(radius[i[3]], radius[i[2]], radius[i[1]], radius[i[0]]);
    const __m256d rj = _mm256_set_pd(radius[j[3]], radius[j[2]], radius[j[1]], radius[j[0]]);
    // The four pairs' constants, transposed.
    const __m256d p0 = _mm256_loadu_pd(&q[0]->reach), p1 = _mm256_loadu_pd(&q[1]->reach),
                  p2 = _mm256_loadu_pd(&q[2]->reach), p3 = _mm256_loadu_pd(&q[3]->reach);
    const Columns pc(p0, p1, p2, p3);
    const __m256d reach = pc.c[0], inv_rsum = pc.c[1], damping = pc.c[2], ct = pc.c[3];
    const V3 st =
        columns(load3(s[0]->data()), load3(s[1]->data()), load3(s[2]->data()), load3(s[3]->data()));
    const __m256d mu = _mm256_loadu_pd(mu_k);

    const V3 d = {sub(xj.x, xi.x), sub(xj.y, xi.y), sub(xj.z, xi.z)};
    const __m256d dist = _mm256_sqrt_pd(dot(d, d));
    const __m256d inv = div(_mm256_set1_pd(1.0), dist);
    const V3 n = {mul(d.x, inv), mul(d.y, inv), mul(d.z, inv)};
    const __m256d gap = sub(dist, reach);
    const V3 dv = {sub(vj.x, vi.x), sub(vj.y, vi.y), sub(vj.z, vi.z)};
    const __m256d vn = dot(dv, n);
    const __m256d fn = _mm256_max_pd(sub(neg(mul(_mm256_set1_pd(r.kn), gap)), mul(damping, vn)),
                                     _mm256_setzero_pd());
    const __m256d a = mul(dist, inv_rsum);
    const __m256d ai = mul(a, ri), aj = mul(a, rj);
    const V3 u = {add(mul(ai, wi.x), mul(aj, wj.x)), add(mul(ai, wi.y), mul(aj, wj.y)),
                  add(mul(ai, wi.z), mul(aj, wj.z))};
    const V3 c = cross(u, n);
    const V3 vc = {sub(dv.x, c.x), sub(dv.y, c.y), sub(dv.z, c.z)};
    const __m256d vcn = dot(vc, n);
    const V3 vt = {sub(vc.x, mul(vcn, n.x)), sub(vc.y, mul(vcn, n.y)), sub(vc.z, mul(vcn, n.z))};
    const __m256d sn = dot(st, n);
    const __m256d dt = _mm256_set1_pd(r.dt), kt = _mm256_set1_pd(r.kt);
    V3 sv = {add(sub(st.x, mul(sn, n.x)), mul(dt, vt.x)),
             add(sub(st.y, mul(sn, n.y)), mul(dt, vt.y)),
             add(sub(st.z, mul(sn, n.z)), mul(dt, vt.z))};
    V3 f = {add(mul(kt, sv.x), mul(ct, vt.x)), add(mul(kt, sv.y), mul(ct, vt.y)),
            add(mul(kt, sv.z), mul(ct, vt.z))};
    const __m256d size2 = dot(f, f);
    const __m256d limit = mul(mu, fn);
    const __m256d touching = _mm256_cmp_pd(gap, _mm256_setzero_pd(), _CMP_LT_OQ);
    const __m256d slip =
        _mm256_and_pd(touching, _mm256_cmp_pd(size2, mul(limit, limit), _CMP_GT_OQ));
    if (_mm256_movemask_pd(slip)) {
        const __m256d scale = div(limit, _mm256_sqrt_pd(size2));
        const V3 fs = {mul(f.x, scale), mul(f.y, scale), mul(f.z, scale)};
        const __m256d inv_kt = _mm256_set1_pd(r.inv_kt);
        const V3 ss = {mul(sub(fs.x, mul(ct, vt.x)), inv_kt), mul(sub(fs.y, mul(ct, vt.y)), inv_kt),
                       mul(sub(fs.z, mul(ct, vt.z)), inv_kt)};
        f = {_mm256_blendv_pd(f.x, fs.x, slip), _mm256_blendv_pd(f.y, fs.y, slip),
             _mm256_blendv_pd(f.z, fs.z, slip)};
        sv = {_mm256_blendv_pd(sv.x, ss.x, slip), _mm256_blendv_pd(sv.y, ss.y, slip),
              _mm256_blendv_pd(sv.z, ss.z, slip)};
    }
    sv = {_mm256_and_pd(sv.x, touching), _mm256_and_pd(sv.y, touching),
          _mm256_and_pd(sv.z, touching)};
    // The stretches back, row by row, the lanes in use only.
    __m256d back[4];
    rows(sv, back);
    for (int k = 0; k < count; ++k)
        store3(s[k]->data(), back[k]);
    const V3 m = cross(n, f);
    return {{sub(mul(fn, n.x), f.x), sub(mul(fn, n.y), f.y), sub(mul(fn, n.z), f.z)},
            {mul(a, m.x), mul(a, m.y), mul(a, m.z)},
            n,
            gap,
            dist,
            static_cast<unsigned>(_mm256_movemask_pd(touching)) & ((1u << count) - 1u)};
}

/// friction_block_regs on each four lanes, stored as FrictionOut.
[[gnu::always_inline]] inline void friction_block_avx2(const FrictionRow& r, const FrictionLanes& l,
                                                       const Vec3* x, const Vec3* v, const Vec3* w,
                                                       const double* radius, FrictionOut& out) {
    out.touching = 0;
    for (int base = 0; base < l.count; base += 4) {
        const avx2::FrictionRegs g = friction_block_regs(r, l, base, x, v, w, radius);
        _mm256_store_pd(out.normal[0] + base, g.normal.x);
        _mm256_store_pd(out.normal[1] + base, g.normal.y);
        _mm256_store_pd(out.normal[2] + base, g.normal.z);
        _mm256_store_pd(out.moment[0] + base, g.moment.x);
        _mm256_store_pd(out.moment[1] + base, g.moment.y);
        _mm256_store_pd(out.moment[2] + base, g.moment.z);
        _mm256_store_pd(out.n[0] + base, g.n.x);
        _mm256_store_pd(out.n[1] + base, g.n.y);
        _mm256_store_pd(out.n[2] + base, g.n.z);
        _mm256_store_pd(out.gap + base, g.gap);
        _mm256_store_pd(out.dist + base, g.dist);
        out.touching |= g.touching << base;
    }
}

namespace avx2 {
/// Lanes base .. base + n - 1's forces, their rows normal[k] and moment[k] for lane
/// base + k, added to their elements' sums f and torque, lane after lane, in
/// add_terms's order (wear_contacts.cpp): f[i] -= normal, torque[i] += r_i moment,
/// f[j] += normal, torque[j] += r_j moment; touching bit k for lane base + k.
/// Consecutive lanes of one lower element i (a row's pairs) keep i's sums in
/// registers, loaded after every earlier lane's additions (an earlier row's pair
/// may have i as its upper element) and stored once: the same additions in the
/// same order, without a store-to-load round trip per pair on i's sums (which
/// chained a row's pairs one after another). Within the run no lane writes i's
/// sums through its upper element, since j > i.
[[gnu::always_inline]] inline void add_rows(const FrictionLanes& l, int base, int n,
                                            unsigned touching, const __m256d* normal,
                                            const __m256d* moment, const double* radius, Vec3* f,
                                            Vec3* torque) {
    int k = 0;
    while (k < n) {
        if (!(touching & (1u << k))) {
            ++k;
            continue;
        }
        const Index i = l.lane[base + k].i;
        double* fi = f[i].data();
        double* ti = torque[i].data();
        const __m256d ri = _mm256_set1_pd(radius[i]);
        __m256d sum_f = load3(fi), sum_t = load3(ti);
        for (; k < n && l.lane[base + k].i == i; ++k) {
            if (!(touching & (1u << k))) continue;
            const Index j = l.lane[base + k].j;
            double* fj = f[j].data();
            double* tj = torque[j].data();
            sum_f = sub(sum_f, normal[k]);
            sum_t = add(sum_t, mul(ri, moment[k]));
            store3(fj, add(load3(fj), normal[k]));
            store3(tj, add(load3(tj), mul(_mm256_set1_pd(radius[j]), moment[k])));
        }
        store3(fi, sum_f);
        store3(ti, sum_t);
    }
}
} // namespace avx2

/// The block's forces added to its elements' sums f (per element) and torque, four
/// lanes at a time (avx2::add_rows).
[[gnu::always_inline]] inline void friction_add_avx2(const FrictionRow& r, const FrictionLanes& l,
                                                     const Vec3* x, const Vec3* v, const Vec3* w,
                                                     const double* radius, Vec3* f, Vec3* torque) {
    for (int base = 0; base < l.count; base += 4) {
        const avx2::FrictionRegs g = friction_block_regs(r, l, base, x, v, w, radius);
        if (!g.touching) continue;
        __m256d normal[4], moment[4];
        avx2::rows(g.normal, normal);
        avx2::rows(g.moment, moment);
        avx2::add_rows(l, base, std::min(4, l.count - base), g.touching, normal, moment, radius, f,
                       torque);
    }
}

} // namespace abrade::mechanics
#endif
