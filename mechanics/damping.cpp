#include "mechanics/damping.hpp"

#include <algorithm>
#include <cmath>

#if defined(__AVX2__)
#include "mechanics/beam_kernel_avx2.hpp"
#endif

namespace abrade::mechanics {

namespace {
#if defined(__AVX2__)
/// sign_of lane by lane: 1, -1 or 0 (also for NaN).
inline __m256d signs(__m256d x) {
    const __m256d zero = _mm256_setzero_pd();
    const __m256d one = _mm256_set1_pd(1.0);
    return _mm256_sub_pd(_mm256_and_pd(_mm256_cmp_pd(x, zero, _CMP_GT_OQ), one),
                         _mm256_and_pd(_mm256_cmp_pd(x, zero, _CMP_LT_OQ), one));
}
/// a . b over x, y, z in Eigen's order for a Vec3: (x + y) + z.
inline double dot3(__m256d a, __m256d b) {
    alignas(32) double p[4];
    _mm256_store_pd(p, _mm256_mul_pd(a, b));
    return (p[0] + p[1]) + p[2];
}
#endif
} // namespace

// Element set[k]: its damping forces out of s.f and s.torque, their power into
// power_[k].
inline void Damping::damp_one(ElementState& s, const DampingFrame* frame, Index k) const {
    const Index i = set[static_cast<size_t>(k)];
    const bool relative = frame && (*frame->members)[static_cast<size_t>(i)];
    const unsigned char held = s.fixed[i];
#if defined(__AVX2__)
    // The scalar lines below, each component in its lane: the same operations,
    // so the same bits (the damping took 130 us of the main job's step in the
    // scalar form with branches, 70 us without them, 30 us so).
    using namespace avx2;
    const __m256d v0 = load3(s.v[i].data());
    const __m256d v = relative ? sub(v0, load3(frame->velocity.data())) : v0;
    const __m256d w = load3(s.w[i].data());
    const __m256d zero = _mm256_setzero_pd();
    const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const __m256d local4 = _mm256_set1_pd(local);
    double* f = s.f[i].data();
    double* t = s.torque[i].data();
    const __m256d f0 = load3(f), t0 = load3(t);
    __m256d df = mul(_mm256_set1_pd(-viscous * s.mass[i]), v);
    df = sub(df, mul(mul(local4, _mm256_and_pd(f0, abs_mask)), signs(v)));
    df = _mm256_blendv_pd(df, zero, held_lanes(held & FixX, held & FixY, held & FixZ));
    __m256d dm = mul(_mm256_set1_pd(-viscous * s.inertia[i]), w);
    if (held & FixRotation)
        dm = zero;
    else
        dm = sub(dm, mul(mul(local4, _mm256_and_pd(t0, abs_mask)), signs(w)));
    store3(f, add(f0, df));
    store3(t, add(t0, dm));
    power_[static_cast<size_t>(k)] = dot3(df, v) + dot3(dm, w);
#else
    const Vec3 v = relative ? Vec3(s.v[i] - frame->velocity) : s.v[i];
    Vec3 df = -viscous * s.mass[i] * v;
    Vec3 dm = -viscous * s.inertia[i] * s.w[i];
    // A held degree of freedom moves as prescribed: damping it would only
    // falsify the force it reads (a platen's reaction) and the energy taken out.
    for (int a = 0; a < 3; ++a) {
        if (held & (FixX << a))
            df[a] = 0.0;
        else
            df[a] -= local * std::abs(s.f[i][a]) * sign_of(v[a]);
        if (held & FixRotation)
            dm[a] = 0.0;
        else
            dm[a] -= local * std::abs(s.torque[i][a]) * sign_of(s.w[i][a]);
    }
    s.f[i] += df;
    s.torque[i] += dm;
    power_[static_cast<size_t>(k)] = df.dot(v) + dm.dot(s.w[i]);
#endif
}

double Damping::apply(ElementState& s, const DampingFrame* frame) const {
    const auto m = static_cast<Index>(set.size());
    prepare();
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < m; ++k)
        damp_one(s, frame, k);
    return power();
}

void Damping::apply_range(ElementState& s, const DampingFrame* frame, Index from, Index to) const {
    const auto first = std::lower_bound(set.begin(), set.end(), from);
    const auto last = std::lower_bound(first, set.end(), to);
    for (auto k = first - set.begin(); k < last - set.begin(); ++k)
        damp_one(s, frame, static_cast<Index>(k));
}

double Damping::power() const {
    // Summed in the set's order: the same bits on any thread count.
    double power = 0.0;
    for (const double p : power_)
        power += p;
    return power;
}

} // namespace abrade::mechanics
