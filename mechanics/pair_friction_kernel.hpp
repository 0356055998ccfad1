#pragma once
// Pair friction's law (contact_laws.hpp: normal spring-dashpot, tangential spring
// with history, Coulomb limit, torques) on up to four pairs at once (of one row or
// several). The scalar lane is the reference; with AVX2 the four lanes run in vector
// registers, lane by lane the scalar operations in the same order (no fused
// multiply-adds: the build sets -ffp-contract=off), so both give the same bits
// (test PairFriction.FourAtATimeMatchesOneAtATimeBitForBit). Every pair friction
// force goes through this one function, in either pass of the contact kernel, so
// the result does not depend on which pairs share a block or on the thread count.
// The law's divisions are multiplications by reciprocals kept per pair, and one
// division per pair (1 / distance) remains.
#include "core/types.hpp"

#include <algorithm>
#include <cmath>

#if defined(__AVX2__)
#include "mechanics/beam_kernel_avx2.hpp"
#endif

namespace abrade::mechanics {

/// A pair's constants, kept per lower candidate from one list (and break) to the
/// next.
struct FrictionPair {
    double reach;     ///< centre distance at which the pair touches (m)
    double inv_rsum;  ///< 1 / (R_i + R_j)
    double damping;   ///< normal dashpot 2 zeta sqrt(k m)
    double damping_t; ///< tangential dashpot 2 zeta sqrt(k_t m)
};

/// The law's constants.
struct FrictionRow {
    double kn, kt; ///< normal and tangential stiffness
    double inv_kt; ///< 1 / kt
    double dt;     ///< the step the history advances by
};

/// One block's inputs, lane k for k < count: the pair's lower element i[k] and
/// upper one j[k], its constants pair[k], the friction coefficient mu[k] and its
/// spring stretch[k] (advanced in place). A block may hold pairs of several rows. Lanes from count
/// on are never read (left unset: clearing them cost 2 % of the contact step).
struct FrictionLanes {
    int count = 0;
    Index i[4];
    Index j[4];
    const FrictionPair* pair[4];
    double mu[4];
    Vec3* stretch[4];
};

/// Per lane (structure of arrays): the term on the lower element, fn n - F_t (it
/// takes minus, j plus), the moment arm/R times n x F_t (each element's torque is
/// its radius times it), the unit normal from i to j, the gap and the distance;
/// touching: bit k set when lane k overlaps (gap < 0).
struct FrictionOut {
    alignas(32) double normal[3][4];
    alignas(32) double moment[3][4];
    alignas(32) double n[3][4];
    alignas(32) double gap[4];
    alignas(32) double dist[4];
    unsigned touching = 0;
};

/// The state of a pair's element: position, velocity, angular velocity, radius.
struct FrictionEnd {
    const Vec3 &x, &v, &w;
    double r;
};

/// The law on one pair (lane k of out). The stretch is set back to zero when the
/// pair does not overlap.
inline void friction_lane(const FrictionRow& r, const FrictionEnd& ei, const FrictionEnd& ej,
                          const FrictionPair& q, double mu, Vec3& stretch, FrictionOut& out,
                          int k) {
    const Vec3 &xi = ei.x, &vi = ei.v, &wi = ei.w, &xj = ej.x, &vj = ej.v, &wj = ej.w;
    const double ri = ei.r, rj = ej.r;
    const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv = 1.0 / dist;
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
    const double gap = dist - q.reach;
    const double dvx = vj[0] - vi[0], dvy = vj[1] - vi[1], dvz = vj[2] - vi[2];
    const double vn = dvx * nx + dvy * ny + dvz * nz; // > 0 separating
    const double push = -(r.kn * gap) - q.damping * vn;
    const double fn = push > 0 ? push : 0.0; // as the vector max(push, 0) reads

    // The contact point splits the distance as the radii do.
    const double a = dist * q.inv_rsum;
    const double ai = a * ri, aj = a * rj;
    const double ux = ai * wi[0] + aj * wj[0], uy = ai * wi[1] + aj * wj[1],
                 uz = ai * wi[2] + aj * wj[2];
    const double vcx = dvx - (uy * nz - uz * ny), vcy = dvy - (uz * nx - ux * nz),
                 vcz = dvz - (ux * ny - uy * nx);
    const double vcn = vcx * nx + vcy * ny + vcz * nz;
    const double vtx = vcx - vcn * nx, vty = vcy - vcn * ny, vtz = vcz - vcn * nz;
    const double sn = stretch[0] * nx + stretch[1] * ny + stretch[2] * nz;
    double sx = stretch[0] - sn * nx + r.dt * vtx, sy = stretch[1] - sn * ny + r.dt * vty,
           sz = stretch[2] - sn * nz + r.dt * vtz;
    const double ct = q.damping_t;
    double fx = r.kt * sx + ct * vtx, fy = r.kt * sy + ct * vty, fz = r.kt * sz + ct * vtz;
    const double size2 = fx * fx + fy * fy + fz * fz;
    const double limit = mu * fn;
    const bool touching = gap < 0;
    // Slipping (only a touching pair: the others' spring lets go): the spring keeps
    // what the limit leaves.
    if (touching && size2 > limit * limit) {
        const double scale = limit / std::sqrt(size2);
        fx *= scale, fy *= scale, fz *= scale;
        sx = (fx - ct * vtx) * r.inv_kt, sy = (fy - ct * vty) * r.inv_kt,
        sz = (fz - ct * vtz) * r.inv_kt;
    }
    stretch = touching ? Vec3(sx, sy, sz) : Vec3::Zero();
    out.normal[0][k] = fn * nx - fx, out.normal[1][k] = fn * ny - fy,
    out.normal[2][k] = fn * nz - fz;
    out.moment[0][k] = a * (ny * fz - nz * fy), out.moment[1][k] = a * (nz * fx - nx * fz),
    out.moment[2][k] = a * (nx * fy - ny * fx);
    out.n[0][k] = nx, out.n[1][k] = ny, out.n[2][k] = nz;
    out.gap[k] = gap;
    out.dist[k] = dist;
    if (touching) out.touching |= 1u << k;
}

/// One lane at a time (the reference, and the portable build's path).
inline void friction_block_scalar(const FrictionRow& r, const FrictionLanes& l, const Vec3* x,
                                  const Vec3* v, const Vec3* w, const double* radius,
                                  FrictionOut& out) {
    out.touching = 0;
    for (int k = 0; k < l.count; ++k) {
        const Index i = l.i[k], j = l.j[k];
        friction_lane(r, {x[i], v[i], w[i], radius[i]}, {x[j], v[j], w[j], radius[j]}, *l.pair[k],
                      l.mu[k], *l.stretch[k], out, k);
    }
}

#if defined(__AVX2__)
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

/// Four lanes in vector registers (lanes past count repeat lane 0 and are not
/// stored); the stretches are written back, the rest returned.
[[gnu::always_inline]] inline avx2::FrictionRegs
friction_block_regs(const FrictionRow& r, const FrictionLanes& l, const Vec3* x, const Vec3* v,
                    const Vec3* w, const double* radius) {
    using namespace avx2;
    Index i[4], j[4];
    const FrictionPair* q[4];
    Vec3* s[4];
    for (int k = 0; k < 4; ++k) {
        const int from = k < l.count ? k : 0;
        i[k] = l.i[from];
        j[k] = l.j[from];
        q[k] = l.pair[from];
        s[k] = l.stretch[from];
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
    const __m256d mu = _mm256_set_pd(l.mu[l.count > 3 ? 3 : 0], l.mu[l.count > 2 ? 2 : 0],
                                     l.mu[l.count > 1 ? 1 : 0], l.mu[0]);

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
    for (int k = 0; k < l.count; ++k)
        store3(s[k]->data(), back[k]);
    const V3 m = cross(n, f);
    return {{sub(mul(fn, n.x), f.x), sub(mul(fn, n.y), f.y), sub(mul(fn, n.z), f.z)},
            {mul(a, m.x), mul(a, m.y), mul(a, m.z)},
            n,
            gap,
            dist,
            static_cast<unsigned>(_mm256_movemask_pd(touching)) & ((1u << l.count) - 1u)};
}

/// friction_block_regs stored as FrictionOut.
[[gnu::always_inline]] inline void friction_block_avx2(const FrictionRow& r, const FrictionLanes& l,
                                                       const Vec3* x, const Vec3* v, const Vec3* w,
                                                       const double* radius, FrictionOut& out) {
    const avx2::FrictionRegs g = friction_block_regs(r, l, x, v, w, radius);
    _mm256_store_pd(out.normal[0], g.normal.x);
    _mm256_store_pd(out.normal[1], g.normal.y);
    _mm256_store_pd(out.normal[2], g.normal.z);
    _mm256_store_pd(out.moment[0], g.moment.x);
    _mm256_store_pd(out.moment[1], g.moment.y);
    _mm256_store_pd(out.moment[2], g.moment.z);
    _mm256_store_pd(out.n[0], g.n.x);
    _mm256_store_pd(out.n[1], g.n.y);
    _mm256_store_pd(out.n[2], g.n.z);
    _mm256_store_pd(out.gap, g.gap);
    _mm256_store_pd(out.dist, g.dist);
    out.touching = g.touching;
}
#endif

/// The block the fastest way this build has.
[[gnu::always_inline]] inline void friction_block(const FrictionRow& r, const FrictionLanes& l,
                                                  const Vec3* x, const Vec3* v, const Vec3* w,
                                                  const double* radius, FrictionOut& out) {
#if defined(__AVX2__)
    friction_block_avx2(r, l, x, v, w, radius, out);
#else
    friction_block_scalar(r, l, x, v, w, radius, out);
#endif
}

} // namespace abrade::mechanics
