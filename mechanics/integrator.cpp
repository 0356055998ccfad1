#include "mechanics/integrator.hpp"

#include <algorithm>
#include <cmath>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace abrade::mechanics {

Integrator::Integrator(const ElementState& s, IntegratorSettings settings)
    : settings_(settings), kick_per_mass_(s.mass.size()), kick_per_inertia_(s.inertia.size()) {
    const double h = 0.5 * settings_.dt;
    for (size_t i = 0; i < s.mass.size(); ++i) {
        kick_per_mass_[i] = h / s.mass[i];
        kick_per_inertia_[i] = h / s.inertia[i];
    }
}

// Component by component: written as Eigen expressions, the compiler kept halves
// of vectors on the stack and read them back whole, and each such read waited for
// the stores (a fifth of the step). The arithmetic is the same, operation by
// operation, so the results are the same bits (tests/unit/test_integrator.cpp).
inline void Integrator::half_kick(ElementState& s, Index i) const {
    const double damping = settings_.local_damping;
    const double* force = s.f[i].data();
    const double* moment = s.torque[i].data();
    double* v = s.v[i].data();
    double* w = s.w[i].data();
    double f[3] = {force[0], force[1], force[2]}, t[3] = {moment[0], moment[1], moment[2]};
    if (damping > 0) {
        const auto sign = [](double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; };
        for (int a = 0; a < 3; ++a) {
            f[a] -= damping * std::abs(f[a]) * sign(v[a]);
            t[a] -= damping * std::abs(t[a]) * sign(w[a]);
        }
    }
    const unsigned char fx = s.fixed[i];
    const double per_mass = kick_per_mass_[i];
    for (int a = 0; a < 3; ++a)
        if (!(fx & (FixX << a))) v[a] += per_mass * f[a];
    if (!(fx & FixRotation)) {
        const double per_inertia = kick_per_inertia_[i];
        for (int a = 0; a < 3; ++a)
            w[a] += per_inertia * t[a];
    }
}

namespace {
/// Four elements' orientations turned by their rotation vectors (rad), each lane
/// as rotated() turns one: lane by lane the loops are the same operations, which
/// the compiler runs four at a time (square roots and divisions were most of the
/// orientation update, one chain of them per element).
struct FourTurns {
    double ax[4], ay[4], az[4];        ///< rotation vectors
    double qx[4], qy[4], qz[4], qw[4]; ///< orientations, turned in place
    void turn(Rotation rotation) {
        if (rotation == Rotation::Series && turn_series()) return;
#if defined(__AVX2__)
        turn_avx2();
#else
        turn_lanes();
#endif
    }
    /// The series of Rotation::Series, when every lane's half angle is small enough
    /// (else nothing is turned and it returns false). Horner's scheme in h^2 for
    /// cos h and sin h / h; the product dq * q as turn_lanes(); then q times
    /// (3 - |q|^2) / 2, which is 1 / |q| to second order in |q|^2 - 1.
    bool turn_series() {
#if defined(__AVX2__)
        return turn_series_avx2();
#else
        return turn_series_lanes();
#endif
    }
    bool turn_series_lanes() {
        double h2[4];
        bool small = true;
        for (int k = 0; k < 4; ++k) {
            h2[k] = 0.25 * (ax[k] * ax[k] + ay[k] * ay[k] + az[k] * az[k]);
            small &= h2[k] < kSeriesHalfAngle * kSeriesHalfAngle;
        }
        if (!small) return false;
        for (int k = 0; k < 4; ++k) {
            const double h = h2[k];
            const double dw = 1.0 + h * (-1.0 / 2.0 + h * (1.0 / 24.0 - h * (1.0 / 720.0)));
            const double sinc =
                0.5 * (1.0 + h * (-1.0 / 6.0 + h * (1.0 / 120.0 - h * (1.0 / 5040.0))));
            const double dx = sinc * ax[k], dy = sinc * ay[k], dz = sinc * az[k];
            const double bx = qx[k], by = qy[k], bz = qz[k], bw = qw[k];
            const double x = (dw * bx + dy * bz) - (dz * by - dx * bw);
            const double y = (dw * by + dy * bw) + (dz * bx - dx * bz);
            const double z = (dw * bz - dy * bx) + (dz * bw + dx * by);
            const double w = (dw * bw - dy * by) - (dz * bz + dx * bx);
            const double scale = 1.5 - 0.5 * ((x * x + z * z) + (y * y + w * w));
            qx[k] = scale * x;
            qy[k] = scale * y;
            qz[k] = scale * z;
            qw[k] = scale * w;
        }
        return true;
    }
    void turn_lanes() {
        double a[4], half[4], sn[4], cs[4], inv[4];
        for (int k = 0; k < 4; ++k) {
            a[k] = std::sqrt(ax[k] * ax[k] + ay[k] * ay[k] + az[k] * az[k]);
            half[k] = 0.5 * a[k];
            inv[k] = a[k] > 0 ? a[k] : 1.0; // a lane that does not turn is kept below
        }
        for (int k = 0; k < 4; ++k)
            ::sincos(half[k], &sn[k], &cs[k]);
        for (int k = 0; k < 4; ++k) {
            // Eigen's AngleAxis to quaternion: cos and sin of the half angle about
            // angle / a, then its vectorised product dq * q in its order of operations.
            const double dw = cs[k], dx = sn[k] * (ax[k] / inv[k]), dy = sn[k] * (ay[k] / inv[k]),
                         dz = sn[k] * (az[k] / inv[k]);
            const double bx = qx[k], by = qy[k], bz = qz[k], bw = qw[k];
            const double x = (dw * bx + dy * bz) - (dz * by - dx * bw);
            const double y = (dw * by + dy * bw) + (dz * bx - dx * bz);
            const double z = (dw * bz - dy * bx) + (dz * bw + dx * by);
            const double w = (dw * bw - dy * by) - (dz * bz + dx * bx);
            // normalized(): the squared norm summed as Eigen's reduction pairs lanes.
            const double n = std::sqrt((x * x + z * z) + (y * y + w * w));
            const bool turns = a[k] > 0;
            qx[k] = turns ? x / n : bx;
            qy[k] = turns ? y / n : by;
            qz[k] = turns ? z / n : bz;
            qw[k] = turns ? w / n : bw;
        }
    }
#if defined(__AVX2__)
    // turn_series_lanes() in registers, the same operations lane by lane.
    bool turn_series_avx2() {
        const auto ld = [](const double* p) { return _mm256_loadu_pd(p); };
        const auto set = [](double x) { return _mm256_set1_pd(x); };
        const auto mul = [](__m256d p, __m256d q) { return _mm256_mul_pd(p, q); };
        const auto add = [](__m256d p, __m256d q) { return _mm256_add_pd(p, q); };
        const auto sub = [](__m256d p, __m256d q) { return _mm256_sub_pd(p, q); };
        const __m256d vx = ld(ax), vy = ld(ay), vz = ld(az);
        const __m256d h = mul(set(0.25), add(add(mul(vx, vx), mul(vy, vy)), mul(vz, vz)));
        const __m256d small =
            _mm256_cmp_pd(h, set(kSeriesHalfAngle * kSeriesHalfAngle), _CMP_LT_OQ);
        if (_mm256_movemask_pd(small) != 0xF) return false;
        const __m256d dw = add(
            set(1.0),
            mul(h, add(set(-1.0 / 2.0), mul(h, sub(set(1.0 / 24.0), mul(h, set(1.0 / 720.0)))))));
        const __m256d sinc = mul(
            set(0.5),
            add(set(1.0), mul(h, add(set(-1.0 / 6.0),
                                     mul(h, sub(set(1.0 / 120.0), mul(h, set(1.0 / 5040.0))))))));
        const __m256d dx = mul(sinc, vx), dy = mul(sinc, vy), dz = mul(sinc, vz);
        const __m256d bx = ld(qx), by = ld(qy), bz = ld(qz), bw = ld(qw);
        const __m256d x = sub(add(mul(dw, bx), mul(dy, bz)), sub(mul(dz, by), mul(dx, bw)));
        const __m256d y = add(add(mul(dw, by), mul(dy, bw)), sub(mul(dz, bx), mul(dx, bz)));
        const __m256d z = add(sub(mul(dw, bz), mul(dy, bx)), add(mul(dz, bw), mul(dx, by)));
        const __m256d w = sub(sub(mul(dw, bw), mul(dy, by)), add(mul(dz, bz), mul(dx, bx)));
        const __m256d scale =
            sub(set(1.5), mul(set(0.5), add(add(mul(x, x), mul(z, z)), add(mul(y, y), mul(w, w)))));
        _mm256_storeu_pd(qx, mul(scale, x));
        _mm256_storeu_pd(qy, mul(scale, y));
        _mm256_storeu_pd(qz, mul(scale, z));
        _mm256_storeu_pd(qw, mul(scale, w));
        return true;
    }
    // turn_lanes() with the four lanes in one register each (the compiler left
    // the divisions one at a time).
    void turn_avx2() {
        const auto ld = [](const double* p) { return _mm256_loadu_pd(p); };
        const auto mul = [](__m256d p, __m256d q) { return _mm256_mul_pd(p, q); };
        const auto add = [](__m256d p, __m256d q) { return _mm256_add_pd(p, q); };
        const auto sub = [](__m256d p, __m256d q) { return _mm256_sub_pd(p, q); };
        const auto div = [](__m256d p, __m256d q) { return _mm256_div_pd(p, q); };
        const __m256d vx = ld(ax), vy = ld(ay), vz = ld(az);
        const __m256d a = _mm256_sqrt_pd(add(add(mul(vx, vx), mul(vy, vy)), mul(vz, vz)));
        const __m256d turns = _mm256_cmp_pd(a, _mm256_setzero_pd(), _CMP_GT_OQ);
        const __m256d inv = _mm256_blendv_pd(_mm256_set1_pd(1.0), a, turns);
        alignas(32) double half[4], sn[4], cs[4];
        _mm256_store_pd(half, mul(_mm256_set1_pd(0.5), a));
        for (int k = 0; k < 4; ++k)
            ::sincos(half[k], &sn[k], &cs[k]);
        const __m256d s = _mm256_load_pd(sn), dw = _mm256_load_pd(cs);
        const __m256d dx = mul(s, div(vx, inv)), dy = mul(s, div(vy, inv)),
                      dz = mul(s, div(vz, inv));
        const __m256d bx = ld(qx), by = ld(qy), bz = ld(qz), bw = ld(qw);
        const __m256d x = sub(add(mul(dw, bx), mul(dy, bz)), sub(mul(dz, by), mul(dx, bw)));
        const __m256d y = add(add(mul(dw, by), mul(dy, bw)), sub(mul(dz, bx), mul(dx, bz)));
        const __m256d z = add(sub(mul(dw, bz), mul(dy, bx)), add(mul(dz, bw), mul(dx, by)));
        const __m256d w = sub(sub(mul(dw, bw), mul(dy, by)), add(mul(dz, bz), mul(dx, bx)));
        const __m256d n = _mm256_sqrt_pd(add(add(mul(x, x), mul(z, z)), add(mul(y, y), mul(w, w))));
        _mm256_storeu_pd(qx, _mm256_blendv_pd(bx, div(x, n), turns));
        _mm256_storeu_pd(qy, _mm256_blendv_pd(by, div(y, n), turns));
        _mm256_storeu_pd(qz, _mm256_blendv_pd(bz, div(z, n), turns));
        _mm256_storeu_pd(qw, _mm256_blendv_pd(bw, div(w, n), turns));
    }
#endif
};
} // namespace

Quat rotated(const Vec3& angle, const Quat& q, Rotation rotation) {
    FourTurns four{};
    for (int k = 0; k < 4; ++k) {
        four.ax[k] = angle.x();
        four.ay[k] = angle.y();
        four.az[k] = angle.z();
        four.qx[k] = q.x();
        four.qy[k] = q.y();
        four.qz[k] = q.z();
        four.qw[k] = q.w();
    }
    four.turn(rotation);
    return Quat(four.qw[0], four.qx[0], four.qy[0], four.qz[0]);
}

void Integrator::kick_drift(ElementState& s, const std::vector<Vec3>* load) const {
    const double dt = settings_.dt;
    const Index n = s.size();
    const Index blocks = (n + 3) / 4;
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < blocks; ++b) {
        const Index first = 4 * b, count = std::min<Index>(4, n - first);
        FourTurns four{};
        four.qw[0] = four.qw[1] = four.qw[2] = four.qw[3] = 1.0;
        for (Index k = 0; k < count; ++k) {
            const Index i = first + k;
            half_kick(s, i);
            double* x = s.x[i].data();
            const double* v = s.v[i].data();
            const double* w = s.w[i].data();
            for (int c = 0; c < 3; ++c)
                x[c] += dt * v[c];
            four.ax[k] = dt * w[0];
            four.ay[k] = dt * w[1];
            four.az[k] = dt * w[2];
            const Quat& q = s.q[i];
            four.qx[k] = q.x();
            four.qy[k] = q.y();
            four.qz[k] = q.z();
            four.qw[k] = q.w();
            s.f[i] = load ? (*load)[i] : Vec3::Zero();
            s.torque[i].setZero();
        }
        four.turn(settings_.rotation);
        for (Index k = 0; k < count; ++k)
            s.q[first + k] = Quat(four.qw[k], four.qx[k], four.qy[k], four.qz[k]);
    }
}

void Integrator::kick(ElementState& s) const {
    const Index n = s.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
        half_kick(s, i);
}

void clear_forces(ElementState& s) {
    const Index n = s.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        s.f[i].setZero();
        s.torque[i].setZero();
    }
}

} // namespace abrade::mechanics
