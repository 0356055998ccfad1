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

/// The deviatoric eigenvalues mu are the roots of g(mu) = mu^3 - J2 mu - J3, whose
/// critical points are +-sqrt(J2 / 3): every x >= sqrt(J2 / 3) with g(x) >= 0 is at
/// or above the largest root (g rises from its local minimum, which is <= 0, there),
/// and every x <= -sqrt(J2 / 3) with g(x) <= 0 at or below the smallest. Newton's
/// steps from such a bound keep it one (g is convex right of the minimum, concave left
/// of the maximum). A uniaxial stress has a double root, where Newton only halves the
/// gap, so a double step is tried first and kept when it is still a bound. The start:
/// Gershgorin's discs and the deviatoric norm's sqrt(2/3) |s|_F, the nearer of the
/// two.
inline Extremes principal_bounds(const std::array<double, 6>& t) {
    const double p = (t[0] + t[1] + t[2]) / 3.0;
    const double a = t[0] - p, b = t[1] - p, c = t[2] - p;
    const double off = t[3] * t[3] + t[4] * t[4] + t[5] * t[5];
    const double j2 = 0.5 * (a * a + b * b + c * c) + off;
    const double j3 =
        a * b * c + 2.0 * t[3] * t[4] * t[5] - a * t[3] * t[3] - b * t[4] * t[4] - c * t[5] * t[5];
    const double rx = std::abs(t[5]) + std::abs(t[4]), ry = std::abs(t[5]) + std::abs(t[3]),
                 rz = std::abs(t[4]) + std::abs(t[3]);
    const double frob = std::sqrt(4.0 * j2 / 3.0); // sqrt(2/3) |s|_F
    const double knee = j2 / 3.0;                  // the critical points' square
    const auto g = [&](double x) { return x * (x * x - j2) - j3; };
    double hi = std::min(std::max({a + rx, b + ry, c + rz}), frob);
    double lo = std::max(std::min({a - rx, b - ry, c - rz}), -frob);
    // A step is kept only where it is still a bound by the test above (rounding near a
    // double root can put an iterate a hair past the root, and Newton's step from
    // there, with g' near zero, far past it); otherwise the last bound stands.
    const auto above = [&](double x) { return x >= 0.0 && x * x >= knee && g(x) >= 0.0; };
    const auto below = [&](double x) { return x <= 0.0 && x * x >= knee && g(x) <= 0.0; };
    // Three steps at most on each side, fewer once a step moves the bound by under a
    // thousandth of the norm (the screening needs no more).
    const double enough = 1e-3 * frob;
    for (int step = 0; step < 3; ++step) {
        const double gh = g(hi), dh = 3.0 * hi * hi - j2;
        if (!(dh > 0.0 && gh > 0.0)) break;
        const double r = gh / dh, twice = hi - 2.0 * r, once = hi - r;
        const double next = above(twice) ? twice : above(once) ? once : hi;
        const bool done = hi - next < enough;
        hi = next;
        if (done) break;
    }
    for (int step = 0; step < 3; ++step) {
        const double gl = g(lo), dl = 3.0 * lo * lo - j2;
        if (!(dl > 0.0 && gl < 0.0)) break;
        const double r = gl / dl, twice = lo - 2.0 * r, once = lo - r;
        const double next = below(twice) ? twice : below(once) ? once : lo;
        const bool done = next - lo < enough;
        lo = next;
        if (done) break;
    }
    // Kept above the rounding of these steps (near a double root g's sign is certain
    // only a few 1e-8 of the stress away) and of the eigenvalues as Eigen's direct
    // solver computes them, so no beam is screened out that the exact test would break.
    const double margin = 1e-6 * (std::abs(p) + frob);
    return {p + hi + margin, p + lo - margin};
}

/// Gershgorin's discs alone: no square root, no division.
inline Extremes gershgorin_bounds(const std::array<double, 6>& t) {
    const double rx = std::abs(t[5]) + std::abs(t[4]), ry = std::abs(t[5]) + std::abs(t[3]),
                 rz = std::abs(t[4]) + std::abs(t[3]);
    const double hi = std::max({t[0] + rx, t[1] + ry, t[2] + rz});
    const double lo = std::min({t[0] - rx, t[1] - ry, t[2] - rz});
    const double margin = 1e-6 * (std::abs(hi) + std::abs(lo)); // as principal_bounds'
    return {hi + margin, lo - margin};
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
    const double first = coulomb_mohr_bound(gershgorin_bounds(t), r, any);
    if (first <= needed || !refine) return {first, false, false};
    const double fine = std::min(first, coulomb_mohr_bound(principal_bounds(t), r, any));
    return {fine, true, fine <= needed};
}

} // namespace abrade::mechanics
