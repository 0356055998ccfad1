#pragma once
// Coulomb-Mohr's envelope sigma_1 - r sigma_3 of a stress tensor (r = sigma_t /
// sigma_c), exact (the eigenvalues) and as an upper bound without them, which the
// element-stress criterion screens its beams with: only a beam whose ends' bounds
// pass its strength needs its own eigenvalues.
#include "core/types.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>

namespace abrade::mechanics {

/// sigma_1 - r sigma_3 of a symmetric stress (xx, yy, zz, yz, xz, xy), from its
/// eigenvalues.
inline double coulomb_mohr_of(const std::array<double, 6>& t, double inverse_ratio) {
    Eigen::Matrix3d m;
    m << t[0], t[5], t[4], t[5], t[1], t[3], t[4], t[3], t[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(m, Eigen::EigenvaluesOnly);
    const Vec3 p = eig.eigenvalues(); // increasing: sigma_3, sigma_2, sigma_1
    return p[2] - inverse_ratio * p[0];
}

/// Bounds sigma_1 <= hi and sigma_3 >= lo.
struct Extremes {
    double hi, lo;
};

/// Gershgorin's discs: sigma_1 <= max(a_ii + sum |a_ij|), sigma_3 >= min(a_ii - sum
/// |a_ij|); no square root, no division.
inline Extremes gershgorin_discs(const std::array<double, 6>& t) {
    const double rx = std::abs(t[5]) + std::abs(t[4]), ry = std::abs(t[5]) + std::abs(t[3]),
                 rz = std::abs(t[4]) + std::abs(t[3]);
    return {std::max({t[0] + rx, t[1] + ry, t[2] + rz}),
            std::min({t[0] - rx, t[1] - ry, t[2] - rz})};
}

/// Bounds widened by far more than their rounding and the eigenvalues' as Eigen's
/// direct solver computes them (which loses digits where two are close; near a double
/// root the cubic's sign below is certain only a few 1e-8 of the stress away), so no
/// beam is screened out that the exact test would break.
inline Extremes widened(const Extremes& e, double scale) {
    const double margin = 1e-6 * scale;
    return {e.hi + margin, e.lo - margin};
}

/// From x at or above the largest root of g(mu) = mu^3 - J2 mu - J3, a nearer such
/// bound. g's critical points are +-sqrt(J2 / 3), and every x >= sqrt(J2 / 3) with
/// g(x) >= 0 is at or above the largest root (g rises from its local minimum, which is
/// <= 0, there); Newton's steps from such a bound keep it one (g is convex there). A
/// uniaxial stress has a double root, where Newton only halves the gap, so a double
/// step is tried first. A step is kept only where the test says it is still a bound
/// (rounding near a double root can put an iterate a hair past the root, and Newton's
/// step from there, with g' near zero, far past it); three steps at most, fewer once a
/// step moves the bound by under a thousandth of `scale` (the screening needs no more).
inline double largest_root_from_above(double x, double j2, double j3, double scale) {
    const auto g = [&](double y) { return y * (y * y - j2) - j3; };
    const auto above = [&](double y) { return y >= 0.0 && 3.0 * y * y >= j2 && g(y) >= 0.0; };
    for (int step = 0; step < 3; ++step) {
        const double gx = g(x), dx = 3.0 * x * x - j2;
        if (!(dx > 0.0 && gx > 0.0)) break;
        const double r = gx / dx, twice = x - 2.0 * r, once = x - r;
        const double next = above(twice) ? twice : above(once) ? once : x;
        const bool done = x - next < 1e-3 * scale;
        x = next;
        if (done) break;
    }
    return x;
}

/// sigma_1 and sigma_3 bounded through the deviatoric eigenvalues, the roots of mu^3 -
/// J2 mu - J3 (the smallest is minus the largest of mu^3 - J2 mu + J3), each refined
/// from the nearer of Gershgorin's discs and the deviatoric norm's sqrt(2/3) |s|_F.
inline Extremes principal_bounds(const std::array<double, 6>& t) {
    const double p = (t[0] + t[1] + t[2]) / 3.0;
    const double a = t[0] - p, b = t[1] - p, c = t[2] - p;
    const double off = t[3] * t[3] + t[4] * t[4] + t[5] * t[5];
    const double j2 = 0.5 * (a * a + b * b + c * c) + off;
    const double j3 =
        a * b * c + 2.0 * t[3] * t[4] * t[5] - a * t[3] * t[3] - b * t[4] * t[4] - c * t[5] * t[5];
    const double frob = std::sqrt(4.0 * j2 / 3.0); // sqrt(2/3) |s|_F
    const Extremes discs = gershgorin_discs(t);
    const double hi = largest_root_from_above(std::min(discs.hi - p, frob), j2, j3, frob);
    const double lo = -largest_root_from_above(std::min(p - discs.lo, frob), j2, -j3, frob);
    return widened({p + hi, p + lo}, std::abs(p) + frob);
}

/// An upper bound of coulomb_mohr_of at the ratio r, or with `any` for every ratio in
/// [0, r] (-r lo is largest at 0 where lo >= 0 and at r where lo < 0).
inline double coulomb_mohr_bound(const Extremes& e, double r, bool any) {
    return e.hi - r * (any ? std::min(e.lo, 0.0) : e.lo);
}

/// A screening bound and what refining it did.
struct Screened {
    double bound;
    bool refined; ///< principal_bounds was taken
    bool cleared; ///< and brought the bound to `needed` or under
};

/// Gershgorin's bound where it already stays at or under `needed` (the weakest strength
/// it screens for: a bound below that needs no refining), else, with `refine`, the
/// smaller of it and principal_bounds'. Refining pays where it clears an element
/// (a compressed grain, where Gershgorin's sigma_1 is far too high) and costs where the
/// stress is truly near the strength (a bend's outer fibre: 18 % more time per step
/// when every such element took it), so the caller decides from what it did.
inline Screened screening_bound(const std::array<double, 6>& t, double r, bool any, double needed,
                                bool refine) {
    const Extremes discs = gershgorin_discs(t);
    const double first =
        coulomb_mohr_bound(widened(discs, std::abs(discs.hi) + std::abs(discs.lo)), r, any);
    if (first <= needed || !refine) return {first, false, false};
    const double fine = std::min(first, coulomb_mohr_bound(principal_bounds(t), r, any));
    return {fine, true, fine <= needed};
}

} // namespace abrade::mechanics
