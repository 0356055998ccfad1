#pragma once
// Pair friction's law (contact_laws.hpp: normal spring-dashpot, tangential spring
// with history, Coulomb limit, torques) on up to eight pairs at once (of one row or
// several). The scalar lane is the reference; with AVX2 four lanes at a time run in
// vector registers, with AVX-512 (pair_friction_avx512.hpp, chosen at run time)
// eight, lane by lane the scalar operations in the same order (no fused
// multiply-adds: the build sets -ffp-contract=off), so all give the same bits
// (test PairFriction.BlocksMatchOneAtATimeBitForBit). Every pair friction
// force goes through this one function, in either pass of the contact kernel, so
// the result does not depend on which pairs share a block or on the thread count.
// The law's divisions are multiplications by reciprocals kept per pair, and one
// division per pair (1 / distance) remains.
#include "core/types.hpp"

#include <algorithm>
#include <cmath>

namespace abrade::mechanics {

/// Whether blocks run eight lanes at a time with AVX-512 (a build with AVX2 on a
/// processor with AVX-512 F, DQ and VL; ABRADE_PAIR_LANES=4 at start keeps four),
/// and the switch tests and benchmarks compare the two paths with (true only where
/// the processor has it).
bool pair_friction_wide();
bool set_pair_friction_wide(bool wide);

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

/// The most pairs a block holds.
inline constexpr int kFrictionLanes = 8;

/// One pair on its way to the law: its lower element i and upper one j, its
/// candidate in the contact kernel, its constants and its spring's stretch (advanced
/// in place). 32 bytes: the near pairs keep it whole, and a block copies it in one.
struct FrictionLane {
    Index i, j, cand;
    const FrictionPair* pair;
    Vec3* stretch;
};

/// One block's inputs, lane k for k < count: the pair lane[k] and its friction
/// coefficient mu[k]. A block may hold pairs of several rows. Lanes from count on
/// are never read (left unset: clearing them cost 2 % of the contact step).
struct FrictionLanes {
    int count = 0;
    FrictionLane lane[kFrictionLanes];
    double mu[kFrictionLanes];
};

/// Per lane (structure of arrays): the term on the lower element, fn n - F_t (it
/// takes minus, j plus), the moment arm/R times n x F_t (each element's torque is
/// its radius times it), the unit normal from i to j, the gap and the distance;
/// touching: bit k set when lane k overlaps (gap < 0).
struct FrictionOut {
    alignas(64) double normal[3][kFrictionLanes];
    alignas(64) double moment[3][kFrictionLanes];
    alignas(64) double n[3][kFrictionLanes];
    alignas(64) double gap[kFrictionLanes];
    alignas(64) double dist[kFrictionLanes];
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
        const FrictionLane& p = l.lane[k];
        const Index i = p.i, j = p.j;
        friction_lane(r, {x[i], v[i], w[i], radius[i]}, {x[j], v[j], w[j], radius[j]}, *p.pair,
                      l.mu[k], *p.stretch, out, k);
    }
}

} // namespace abrade::mechanics
