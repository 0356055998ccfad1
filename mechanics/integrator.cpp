#include "mechanics/integrator.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#if defined(__AVX2__)
#include "mechanics/beam_kernel_avx2.hpp"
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
        for (int a = 0; a < 3; ++a) {
            f[a] -= damping * std::abs(f[a]) * sign_of(v[a]);
            t[a] -= damping * std::abs(t[a]) * sign_of(w[a]);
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
/// dq * q component by component, in Eigen's vectorised order of operations; T is
/// double (one lane) or, with AVX2, __m256d (four), whose operators below are the
/// same operations lane by lane.
template <class T> struct Product {
    T x, y, z, w;
    Product(T dw, T dx, T dy, T dz, T bx, T by, T bz, T bw)
        : x((dw * bx + dy * bz) - (dz * by - dx * bw)),
          y((dw * by + dy * bw) + (dz * bx - dx * bz)),
          z((dw * bz - dy * bx) + (dz * bw + dx * by)),
          w((dw * bw - dy * by) - (dz * bz + dx * bx)) {}
    /// |.|^2 summed as Eigen's reduction pairs lanes.
    T squared_norm() const { return (x * x + z * z) + (y * y + w * w); }
};
/// cos h and sin h / (2 h) from h^2 (Rotation::Series), Horner's scheme.
template <class T> T series_cos(T h, T one) {
    return one + h * (T(-1.0 / 2.0) + h * (T(1.0 / 24.0) - h * T(1.0 / 720.0)));
}
template <class T> T series_half_sinc(T h, T one) {
    return T(0.5) * (one + h * (T(-1.0 / 6.0) + h * (T(1.0 / 120.0) - h * T(1.0 / 5040.0))));
}

#if defined(__AVX2__)
/// __m256d with the arithmetic Product and the series need (no fused operations:
/// each is the one instruction, as the lanes' scalar code).
struct V4 {
    __m256d v;
    V4(__m256d x) : v(x) {}
    explicit V4(double x) : v(_mm256_set1_pd(x)) {}
    static V4 load(const double* p) { return _mm256_loadu_pd(p); }
    void store(double* p) const { _mm256_storeu_pd(p, v); }
    friend V4 operator*(V4 a, V4 b) { return _mm256_mul_pd(a.v, b.v); }
    friend V4 operator+(V4 a, V4 b) { return _mm256_add_pd(a.v, b.v); }
    friend V4 operator-(V4 a, V4 b) { return _mm256_sub_pd(a.v, b.v); }
    friend V4 operator/(V4 a, V4 b) { return _mm256_div_pd(a.v, b.v); }
};
#endif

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
    /// (else nothing is turned and it returns false); the product dq * q as the
    /// exact turn's, then q times (3 - |q|^2) / 2, which is 1 / |q| to second order
    /// in |q|^2 - 1.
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
            const double dw = series_cos(h2[k], 1.0), sinc = series_half_sinc(h2[k], 1.0);
            const Product<double> p(dw, sinc * ax[k], sinc * ay[k], sinc * az[k], qx[k], qy[k],
                                    qz[k], qw[k]);
            const double scale = 1.5 - 0.5 * p.squared_norm();
            qx[k] = scale * p.x;
            qy[k] = scale * p.y;
            qz[k] = scale * p.z;
            qw[k] = scale * p.w;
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
            // angle / a, then normalized().
            const Product<double> p(cs[k], sn[k] * (ax[k] / inv[k]), sn[k] * (ay[k] / inv[k]),
                                    sn[k] * (az[k] / inv[k]), qx[k], qy[k], qz[k], qw[k]);
            const double n = std::sqrt(p.squared_norm());
            if (a[k] > 0) {
                qx[k] = p.x / n;
                qy[k] = p.y / n;
                qz[k] = p.z / n;
                qw[k] = p.w / n;
            }
        }
    }
#if defined(__AVX2__)
    // turn_series_lanes() in registers, the same operations lane by lane.
    bool turn_series_avx2() {
        const V4 vx = V4::load(ax), vy = V4::load(ay), vz = V4::load(az);
        const V4 h = V4(0.25) * ((vx * vx + vy * vy) + vz * vz);
        const __m256d small =
            _mm256_cmp_pd(h.v, _mm256_set1_pd(kSeriesHalfAngle * kSeriesHalfAngle), _CMP_LT_OQ);
        if (_mm256_movemask_pd(small) != 0xF) return false;
        const V4 one(1.0), sinc = series_half_sinc(h, one);
        const Product<V4> p(series_cos(h, one), sinc * vx, sinc * vy, sinc * vz, V4::load(qx),
                            V4::load(qy), V4::load(qz), V4::load(qw));
        const V4 scale = V4(1.5) - V4(0.5) * p.squared_norm();
        (scale * p.x).store(qx);
        (scale * p.y).store(qy);
        (scale * p.z).store(qz);
        (scale * p.w).store(qw);
        return true;
    }
    // turn_lanes() with the four lanes in one register each (the compiler left
    // the divisions one at a time).
    void turn_avx2() {
        const V4 vx = V4::load(ax), vy = V4::load(ay), vz = V4::load(az);
        const __m256d a = _mm256_sqrt_pd((vx * vx + vy * vy + vz * vz).v);
        const __m256d turns = _mm256_cmp_pd(a, _mm256_setzero_pd(), _CMP_GT_OQ);
        const V4 inv = _mm256_blendv_pd(_mm256_set1_pd(1.0), a, turns);
        alignas(32) double half[4], sn[4], cs[4];
        _mm256_store_pd(half, _mm256_mul_pd(_mm256_set1_pd(0.5), a));
        for (int k = 0; k < 4; ++k)
            ::sincos(half[k], &sn[k], &cs[k]);
        const V4 s = _mm256_load_pd(sn);
        const V4 bx = V4::load(qx), by = V4::load(qy), bz = V4::load(qz), bw = V4::load(qw);
        const Product<V4> p(_mm256_load_pd(cs), s * (vx / inv), s * (vy / inv), s * (vz / inv), bx,
                            by, bz, bw);
        const V4 n = _mm256_sqrt_pd(p.squared_norm().v);
        _mm256_storeu_pd(qx, _mm256_blendv_pd(bx.v, (p.x / n).v, turns));
        _mm256_storeu_pd(qy, _mm256_blendv_pd(by.v, (p.y / n).v, turns));
        _mm256_storeu_pd(qz, _mm256_blendv_pd(bz.v, (p.z / n).v, turns));
        _mm256_storeu_pd(qw, _mm256_blendv_pd(bw.v, (p.w / n).v, turns));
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

namespace {
/// Runs body(a, b) over [0, n) split as ranges says (each start taken down to a
/// multiple of `align`), else in even static parts.
template <class Body>
void over_ranges(Index n, const std::vector<Index>* ranges, Index align, Body body) {
    const int threads = omp_get_max_threads();
    if (!ranges || ranges->size() != static_cast<size_t>(threads) + 1 || threads == 1) {
        // Blocks of 64 aligned groups: a call per element cost a third of the loop.
        const Index block = 64 * align, parts = (n + block - 1) / block;
#pragma omp parallel for schedule(static)
        for (Index b = 0; b < parts; ++b)
            body(block * b, std::min<Index>(n, block * (b + 1)));
        return;
    }
    const auto start = [&](int t) {
        return t == 0 ? 0 : t == threads ? n : std::min(n, (*ranges)[t] / align * align);
    };
#pragma omp parallel num_threads(threads)
    {
        const int nt = omp_get_num_threads(), me = omp_get_thread_num();
        for (int t = me; t < threads; t += nt)
            body(start(t), std::max(start(t), start(t + 1)));
    }
}
} // namespace

void Integrator::kick_drift(ElementState& s, const std::vector<Vec3>* load,
                            const std::vector<Index>* ranges) const {
    // Without orientations nothing is turned, and any start will do.
    over_ranges(s.size(), ranges, s.oriented() ? 4 : 1,
                [&](Index from, Index to) { kick_drift_part(s, load, from, to); });
}

void Integrator::kick_drift_part(ElementState& s, const std::vector<Vec3>* load, Index from,
                                 Index to) const {
    if (!s.oriented()) {
        kick_drift_range(s, load, from, to);
        return;
    }
    const double dt = settings_.dt;
    for (Index first = from; first < to; first += 4) {
        const Index count = std::min<Index>(4, to - first);
#if defined(__AVX2__)
        if (count == 4 && settings_.local_damping <= 0) {
            kick_drift_turn_four(s, load, first);
            continue;
        }
#endif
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

#if defined(__AVX2__)
// The loop above on four elements without local damping, each element's three
// components in one register: lane by lane the same operations (v + h/m f, x + dt v,
// dt w), the held components kept by a blend, the rotation vectors and orientations
// turned to FourTurns' columns and back by transposes. The same bits (tests
// Integrator.*); the scalar loop moved each component through memory.
void Integrator::kick_drift_turn_four(ElementState& s, const std::vector<Vec3>* load,
                                      Index first) const {
    using namespace avx2;
    const __m256d dt = _mm256_set1_pd(settings_.dt);
    __m256d angle[4], orientation[4];
    for (int k = 0; k < 4; ++k) {
        const Index i = first + k;
        const unsigned char fx = s.fixed[i];
        const __m256d held = held_lanes(fx & FixX, fx & FixY, fx & FixZ);
        double* v = s.v[i].data();
        double* w = s.w[i].data();
        double* x = s.x[i].data();
        const __m256d v0 = load3(v);
        const __m256d v1 = _mm256_blendv_pd(
            add(v0, mul(_mm256_set1_pd(kick_per_mass_[i]), load3(s.f[i].data()))), v0, held);
        store3(v, v1);
        __m256d w1 = load3(w);
        if (!(fx & FixRotation))
            w1 = add(w1, mul(_mm256_set1_pd(kick_per_inertia_[i]), load3(s.torque[i].data())));
        store3(w, w1);
        store3(x, add(load3(x), mul(dt, v1)));
        angle[k] = mul(dt, w1);
        orientation[k] = _mm256_loadu_pd(s.q[i].coeffs().data()); // x, y, z, w
        store3(s.f[i].data(), load ? load3((*load)[i].data()) : _mm256_setzero_pd());
        store3(s.torque[i].data(), _mm256_setzero_pd());
    }
    FourTurns four;
    const Columns a(angle[0], angle[1], angle[2], angle[3]);
    const Columns q(orientation[0], orientation[1], orientation[2], orientation[3]);
    _mm256_storeu_pd(four.ax, a.c[0]);
    _mm256_storeu_pd(four.ay, a.c[1]);
    _mm256_storeu_pd(four.az, a.c[2]);
    _mm256_storeu_pd(four.qx, q.c[0]);
    _mm256_storeu_pd(four.qy, q.c[1]);
    _mm256_storeu_pd(four.qz, q.c[2]);
    _mm256_storeu_pd(four.qw, q.c[3]);
    four.turn(settings_.rotation);
    const Columns back(_mm256_loadu_pd(four.qx), _mm256_loadu_pd(four.qy), _mm256_loadu_pd(four.qz),
                       _mm256_loadu_pd(four.qw));
    for (int k = 0; k < 4; ++k)
        _mm256_storeu_pd(s.q[first + k].coeffs().data(), back.c[k]);
}
#endif

void Integrator::kick_drift_range(ElementState& s, const std::vector<Vec3>* load, Index from,
                                  Index to) const {
    const double dt = settings_.dt;
    for (Index i = from; i < to; ++i) {
        half_kick(s, i);
        double* x = s.x[i].data();
        const double* v = s.v[i].data();
        for (int c = 0; c < 3; ++c)
            x[c] += dt * v[c];
        s.f[i] = load ? (*load)[i] : Vec3::Zero();
        s.torque[i].setZero();
    }
}

void Integrator::kick_range(ElementState& s, Index from, Index to) const {
    for (Index i = from; i < to; ++i)
        half_kick(s, i);
}

void Integrator::kick(ElementState& s, const std::vector<Index>* ranges) const {
    over_ranges(s.size(), ranges, 1, [&](Index from, Index to) { kick_range(s, from, to); });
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
