#include "mechanics/cohesive_beams.hpp"

#include "mechanics/beam_kernel_avx2.hpp"
#include "mechanics/stress_envelope.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace abrade::mechanics {

namespace {
/// Everything one beam's forces, stresses and energy follow from, in one place for
/// the three users. (The expressions keep the operation order of the first kernel,
/// so results did not move by a bit when it was made faster.)
struct Kinematics {
    Vec3 d, n, phi_i, phi_j, mi, mj;
    double len, axial, kb, psi, torsion;
};

template <class Hot>
[[gnu::always_inline]] inline Kinematics kinematics(const Hot& b, const ElementState& s) {
    Kinematics k;
    k.d = s.x[b.j] - s.x[b.i];
    k.len = k.d.norm();
    k.n = k.d / k.len;
    k.axial = b.ea * ((k.len - b.l0) / b.l0); // tension > 0

    const Vec3 a(b.a[0], b.a[1], b.a[2]);
    const Vec3 ei = s.q[b.i] * a, ej = s.q[b.j] * a;
    k.phi_i = k.n.cross(ei);
    k.phi_j = k.n.cross(ej);
    k.kb = b.two_ei / k.len;
    k.mi = -k.kb * (2.0 * k.phi_i + k.phi_j);
    k.mj = -k.kb * (k.phi_i + 2.0 * k.phi_j);

    // Twist: rotation of j relative to i about the axis (both ends start with the
    // identity orientation, so the rest relative rotation is the identity).
    const Quat rel = s.q[b.j] * s.q[b.i].conjugate();
    const Vec3 rv = (rel.w() < 0 ? -2.0 : 2.0) * rel.vec(); // small-angle rotation vector
    k.psi = rv.dot(k.n);
    k.torsion = b.gj / k.len * k.psi;
    return k;
}

struct Section {
    double area, inertia, polar;
};
inline Section section(double rb) {
    const double r2 = rb * rb;
    const double inertia = 0.25 * kPi * r2 * r2;
    return {kPi * r2, inertia, 2.0 * inertia};
}

struct Stress {
    double sigma, tau, von_mises, bending;
};
[[gnu::always_inline]] inline Stress stress(const Kinematics& k, double rb) {
    const Section c = section(rb);
    const double bend = std::sqrt(std::max(k.mi.squaredNorm(), k.mj.squaredNorm()));
    const double bending = bend * rb / c.inertia;
    const double sigma = k.axial / c.area + bending;
    const double tau = std::abs(k.torsion) * rb / c.polar;
    return {sigma, tau, std::sqrt(sigma * sigma + 3.0 * tau * tau), bending};
}

/// Coulomb-Mohr's sigma_1 - sigma_3 / m for a normal stress s and a shear tau
/// (principal stresses s / 2 +- sqrt(s^2 / 4 + tau^2)).
inline double mohr_envelope(double s, double tau, double inverse_ratio) {
    const double r = std::sqrt(0.25 * s * s + tau * tau);
    return 0.5 * s + r - inverse_ratio * (0.5 * s - r);
}

/// Coulomb-Mohr's equivalent tensile stress of the worse extreme fibre (header).
inline double coulomb_mohr(const Stress& st, double inverse_ratio) {
    return std::max(mohr_envelope(st.sigma, st.tau, inverse_ratio),
                    mohr_envelope(st.sigma - 2.0 * st.bending, st.tau, inverse_ratio));
}

/// The same envelope on the beam's section as a whole (header): s = N / A, tau =
/// |V| / A + |M_t| r_b / J, the bending moments left out.
inline double axial_coulomb_mohr(const Kinematics& k, double rb, double inverse_ratio) {
    const Section c = section(rb);
    const double s = k.axial / c.area;
    const double shear = k.n.cross(k.mi + k.mj).norm() / k.len;
    const double tau = shear / c.area + std::abs(k.torsion) * rb / c.polar;
    return mohr_envelope(s, tau, inverse_ratio);
}
/// The stress a beam's strength is compared with, by the criterion.
inline double equivalent(FailureCriterion c, double inverse_ratio, const Kinematics& m, double rb) {
    switch (c) {
    case FailureCriterion::VonMises:
        return stress(m, rb).von_mises;
    case FailureCriterion::CoulombMohr:
        return coulomb_mohr(stress(m, rb), inverse_ratio);
    case FailureCriterion::AxialCoulombMohr:
        return axial_coulomb_mohr(m, rb, inverse_ratio);
    case FailureCriterion::ElementStress: // from the elements' stresses, not the beam's
        break;
    }
    return 0.0;
}
} // namespace

CohesiveBeams::CohesiveBeams(const core::BeamStore& beams, const core::ElementStore& elements,
                             const BeamSection& section)
    : i_(beams.i), j_(beams.j) {
    const auto nb = static_cast<size_t>(beams.size());
    hot_.resize(nb);
    load_.assign(nb, Load{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
    rb_.resize(nb);
    e_.resize(nb);
    nu_.assign(nb, section.poisson);
    strength_.assign(nb, kInf);
    break_time_.assign(nb, -1.0);
    broken_.assign(nb, 0);
    for (size_t k = 0; k < nb; ++k) {
        Hot& b = hot_[k];
        b.i = i_[k];
        b.j = j_[k];
        b.l0 = beams.length0[k];
        rb_[k] = section.radius_ratio * 0.5 * (elements.radius[b.i] + elements.radius[b.j]);
        // Elements start with the identity orientation: one rest direction for both.
        const Vec3 a = (elements.position[b.j] - elements.position[b.i]).normalized();
        std::copy(a.data(), a.data() + 3, b.a);
    }
    for (Index k = 0; k < size(); ++k)
        set_youngs_modulus(k, section.youngs_modulus);
    inc_ = core::build_incidence(i_, j_, elements.size());
}

void CohesiveBeams::element_ranges(std::vector<Index>& out) const {
    out.clear();
    const Schedule& sc = schedule_;
    if (sc.threads == 0) return;
    for (int t = 0; t < sc.threads; ++t)
        out.push_back(sc.chunk_element[static_cast<size_t>(sc.slot_chunk[static_cast<size_t>(t)])]);
    out.push_back(sc.chunk_element.back());
}

void CohesiveBeams::build_schedule(int threads) {
    Schedule& sc = schedule_;
    sc = Schedule{};
    sc.threads = threads;
    const Index n = static_cast<Index>(inc_.offset.size()) - 1;
    const auto total = static_cast<double>(inc_.offset[n]);
    // Slots: contiguous element ranges of beam ends in the shares of shares_ (equal
    // at first); chunks inside them of about kChunkIncidences.
    std::vector<Index> slot_of(static_cast<size_t>(n)), chunk_of(static_cast<size_t>(n));
    sc.slot_chunk.push_back(0);
    Index e = 0;
    for (int slot = 0; slot < threads; ++slot) {
        const auto end_ends = static_cast<Index>(total * shares_.before(slot + 1));
        Index stop = slot + 1 == threads ? n : e;
        while (stop < n && inc_.offset[stop] < end_ends)
            ++stop;
        while (e < stop) {
            const Index c = static_cast<Index>(sc.chunk_element.size());
            sc.chunk_element.push_back(e);
            const Index begin = inc_.offset[e];
            do {
                slot_of[e] = slot;
                chunk_of[e] = c;
                ++e;
            } while (e < stop && inc_.offset[e] - begin < kChunkIncidences);
        }
        sc.slot_chunk.push_back(static_cast<Index>(sc.chunk_element.size()));
    }
    sc.chunk_element.push_back(n);
    const size_t chunks = sc.chunk_element.size() - 1;
    // Each beam is computed in the chunk of its lower element, and again by the slot
    // of its higher element when that is a later slot.
    std::vector<std::vector<Index>> per_chunk(chunks), per_slot(static_cast<size_t>(threads));
    for (Index k = 0; k < size(); ++k) {
        const Index lo = std::min(i_[k], j_[k]), hi = std::max(i_[k], j_[k]);
        per_chunk[static_cast<size_t>(chunk_of[lo])].push_back(k);
        if (slot_of[hi] != slot_of[lo]) per_slot[static_cast<size_t>(slot_of[hi])].push_back(k);
    }
    sc.chunk_beam.push_back(0);
    for (const auto& list : per_chunk) {
        sc.compute.insert(sc.compute.end(), list.begin(), list.end());
        sc.chunk_beam.push_back(static_cast<Index>(sc.compute.size()));
    }
    sc.slot_halo.push_back(0);
    for (const auto& list : per_slot) {
        sc.halo.insert(sc.halo.end(), list.begin(), list.end());
        sc.slot_halo.push_back(static_cast<Index>(sc.halo.size()));
    }
    sc.gather.resize(inc_.beam.size());
    for (Index el = 0; el < n; ++el) {
        const Index slot = slot_of[el];
        for (Index p = inc_.offset[el]; p < inc_.offset[el + 1]; ++p) {
            const Index k = inc_.beam[p];
            const Index second = j_[k] == el ? 1 : 0;
            if (slot_of[std::min(i_[k], j_[k])] == slot) {
                sc.gather[p] = 4 * k + second;
                continue;
            }
            const auto first = sc.halo.begin() + sc.slot_halo[slot];
            const auto last = sc.halo.begin() + sc.slot_halo[slot + 1];
            const auto h = static_cast<Index>(std::lower_bound(first, last, k) - sc.halo.begin());
            sc.gather[p] = 4 * h + 2 + second;
        }
    }
    halo_load_.assign(sc.halo.size(), Load{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
    // Never fewer lists than before: one may still hold beams for apply_failure.
    over_.resize(std::max(over_.size(), static_cast<size_t>(threads)));
}

void CohesiveBeams::set_youngs_modulus(Index k, double e) {
    const Section c = section(rb_[k]);
    const double g = e / (2.0 * (1.0 + nu_[k]));
    Hot& b = hot_[k];
    e_[k] = e;
    b.ea = e * c.area;
    b.two_ei = 2.0 * e * c.inertia;
    b.gj = g * c.polar;
}

void CohesiveBeams::set_failure_criterion(FailureCriterion c, double compressive_ratio) {
    if (!(compressive_ratio >= 1.0))
        throw std::invalid_argument("the compressive strength ratio must be at least 1");
    if (c == FailureCriterion::ElementStress && element_volume_.empty())
        throw std::invalid_argument("the element-stress criterion needs the elements' volumes");
    criterion_ = c;
    inverse_ratio_ = 1.0 / compressive_ratio;
}

void CohesiveBeams::set_element_stress_criterion(double compressive_ratio,
                                                 std::vector<double> volumes, int rings) {
    if (volumes.size() + 1 != inc_.offset.size())
        throw std::invalid_argument("one volume per element, please");
    if (rings < 1) throw std::invalid_argument("the element stress needs at least one ring");
    rings_ = rings;
    for (const double v : volumes)
        if (!(v > 0.0)) throw std::invalid_argument("element volumes must be positive");
    element_volume_ = std::move(volumes);
    element_stress_.assign(element_volume_.size(), Sym3{});
    element_eq_.assign(element_volume_.size(), 0.0);
    neighbourhood_stress_.assign(element_volume_.size(), Sym3{});
    weighted_[0].assign(element_volume_.size(), Sym3{});
    if (rings_ > 1) weighted_[1].assign(element_volume_.size(), Sym3{});
    intact_version_ = -1;
    set_failure_criterion(FailureCriterion::ElementStress, compressive_ratio);
}

void CohesiveBeams::set_ratio_per_beam() {
    if (criterion_ != FailureCriterion::ElementStress)
        throw std::invalid_argument("a ratio per beam needs the element-stress criterion");
    // Each element's screening bound takes the largest of its own beams' ratios.
    inverse_ratio_beam_.assign(hot_.size(), inverse_ratio_);
}

void CohesiveBeams::element_stresses(const ElementState& s) {
    const auto n = static_cast<Index>(element_volume_.size());
    if (intact_version_ != broken_version_) list_intact();
#pragma omp parallel for schedule(static)
    for (Index e = 0; e < n; ++e) {
        Sym3 t{};
        // Each element sums its own beams in increasing index: thread-count independent.
        // Only the intact: a broken beam's load is zero (clear), and a sum that starts
        // at +0 is the same with its +-0 terms or without them.
        for (Index q = intact_offset_[e]; q < intact_offset_[e + 1]; ++q) {
            const Index k = intact_[q].beam;
            const Vec3 d = s.x[j_[k]] - s.x[i_[k]];
            const Vec3 f = -load_[k].fj; // tension: the beam pulls j back, -F_j along d
            t[0] += f.x() * d.x();
            t[1] += f.y() * d.y();
            t[2] += f.z() * d.z();
            t[3] += 0.5 * (f.y() * d.z() + f.z() * d.y());
            t[4] += 0.5 * (f.x() * d.z() + f.z() * d.x());
            t[5] += 0.5 * (f.x() * d.y() + f.y() * d.x());
        }
        const double w = 0.5 / element_volume_[e]; // each beam counts half at each end
        for (double& c : t)
            c *= w;
        element_stress_[e] = t;
        for (size_t c = 0; c < 6; ++c)
            weighted_[0][e][c] = element_volume_[e] * t[c];
    }
    // The stress of its neighbourhood: its own and its bonded neighbours' virials,
    // weighted by volume (one element's virial swings with the force chains through
    // it; measured: docs/validation.md), once per ring, each ring from the last.
    for (int r = 0; r < rings_; ++r)
        neighbourhood_mean(r);
}

void CohesiveBeams::list_intact() {
    const auto n = static_cast<Index>(element_volume_.size());
    intact_offset_.assign(static_cast<size_t>(n) + 1, 0);
    intact_.clear();
    neighbourhood_volume_.resize(static_cast<size_t>(n));
    for (Index e = 0; e < n; ++e) {
        double v = element_volume_[e]; // summed as the rings summed it, in this order
        for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
            const Index k = inc_.beam[p];
            if (broken_[k]) continue;
            const Index o = i_[k] == e ? j_[k] : i_[k];
            intact_.push_back({o, k});
            v += element_volume_[o];
        }
        neighbourhood_volume_[e] = v;
        intact_offset_[e + 1] = static_cast<Index>(intact_.size());
    }
    intact_version_ = broken_version_;
}

void CohesiveBeams::neighbourhood_mean(int ring) {
    const auto n = static_cast<Index>(element_volume_.size());
    const bool per_beam = !inverse_ratio_beam_.empty();
    const bool last = ring + 1 == rings_;
    const std::vector<Sym3>& from = weighted_[ring % 2];
    std::vector<Sym3>& next = weighted_[(ring + 1) % 2];
    // Refining the screening bounds is kept while it clears a quarter of the elements
    // it is tried on, and tried again every 64th step when it is not.
    const bool refine = last && (refine_screen_ || screen_calls_ % 64 == 0);
    if (last) ++screen_calls_;
    long refined = 0, cleared = 0;
#pragma omp parallel for schedule(static) reduction(+ : refined, cleared)
    for (Index e = 0; e < n; ++e) {
        Sym3 t = from[e];
        double largest = 0.0;  // the largest sigma_t / sigma_c of its intact beams
        double weakest = kInf; // and their smallest strength
        for (Index q = intact_offset_[e]; q < intact_offset_[e + 1]; ++q) {
            const Bonded b = intact_[q];
            for (size_t c = 0; c < 6; ++c)
                t[c] += from[b.other][c];
            if (last) {
                if (per_beam) largest = std::max(largest, inverse_ratio_beam_[b.beam]);
                weakest = std::min(weakest, strength_[b.beam]);
            }
        }
        const double v = neighbourhood_volume_[e];
        for (double& c : t)
            c /= v;
        if (!last) {
            for (size_t c = 0; c < 6; ++c)
                next[e][c] = element_volume_[e] * t[c];
            continue;
        }
        neighbourhood_stress_[e] = t;
        // The screening bound, in the same pass: with a ratio per beam, for the largest
        // of the element's own beams (every beam it screens is one of them; the largest
        // of all, in a grain whose cold beams take m 500 and its hot ones 2.6, let
        // through half the intact beams to the eigenvalues).
        const Screened b =
            screening_bound(t, per_beam ? largest : inverse_ratio_, per_beam, weakest, refine);
        element_eq_[e] = b.bound;
        refined += b.refined ? 1 : 0;
        cleared += b.cleared ? 1 : 0;
    }
    if (refined > 0) refine_screen_ = 4 * cleared >= refined;
}

double CohesiveBeams::element_equivalent(Index k) const {
    const Sym3& a = neighbourhood_stress_[i_[k]];
    const Sym3& b = neighbourhood_stress_[j_[k]];
    Sym3 m;
    for (size_t c = 0; c < 6; ++c)
        m[c] = 0.5 * (a[c] + b[c]);
    return coulomb_mohr_of(m,
                           inverse_ratio_beam_.empty() ? inverse_ratio_ : inverse_ratio_beam_[k]);
}

void CohesiveBeams::find_element_overloads(const ElementState& s) {
    element_stresses(s);
    for (auto& over : over_)
        over.clear();
    std::vector<Index>& over = over_.front();
    // The envelope is convex in the stress, so a beam's (at the mean of its ends'
    // stresses) is at most the larger of its ends', and each end's at most its bound:
    // only the beams whose ends' bounds pass their strength need their own.
    for (Index k = 0; k < size(); ++k)
        if (!broken_[k] && std::max(element_eq_[i_[k]], element_eq_[j_[k]]) > strength_[k] &&
            element_equivalent(k) > strength_[k])
            over.push_back(k);
}

void CohesiveBeams::set_strength(Index k, double s) {
    breakable_ += (std::isfinite(s) ? 1 : 0) - (std::isfinite(strength_[k]) ? 1 : 0);
    strength_[k] = s;
}

template <bool kCheckStrength>
void CohesiveBeams::loads_of_one(const ElementState& s, Index k, Load* out,
                                 std::vector<Index>* over) {
    const Hot& b = hot_[k];
    const Kinematics m = kinematics(b, s);
    Load& l = *out;
    l.fj = -m.axial * m.n + m.d.cross(m.mi + m.mj) / (m.len * m.len);
    l.mi = m.mi + m.torsion * m.n;
    l.mj = m.mj - m.torsion * m.n;
    if constexpr (kCheckStrength) {
        if (equivalent(criterion_, inverse_ratio_, m, rb_[k]) > strength_[k]) over->push_back(k);
    }
}

template <bool kCheckStrength>
void CohesiveBeams::loads_of_four(const ElementState& s, Index k0, Load* out,
                                  std::vector<Index>* over) {
#if defined(__AVX2__)
    using namespace avx2;
    static_assert(sizeof(Hot) == 64 && offsetof(Hot, l0) == 8 && offsetof(Hot, a) == 40);
    static_assert(sizeof(Vec3) == 24 && sizeof(Quat) == 32);
    const Hot* h = &hot_[k0];
    // One Hot is eight doubles: (i and j, l0, EA, 2 EI) and (GJ, a).
    const auto row = [&](int l, int half) {
        return _mm256_loadu_pd(reinterpret_cast<const double*>(&h[l]) + 4 * half);
    };
    const Columns lo(row(0, 0), row(1, 0), row(2, 0), row(3, 0));
    const Columns hi(row(0, 1), row(1, 1), row(2, 1), row(3, 1));
    const __m256d l0 = lo.c[1], ea = lo.c[2], two_ei = lo.c[3], gj = hi.c[0];
    const V3 a{hi.c[1], hi.c[2], hi.c[3]};

    const auto x_of = [&](Index e) { return load3(s.x[static_cast<size_t>(e)].data()); };
    const Columns xi(x_of(h[0].i), x_of(h[1].i), x_of(h[2].i), x_of(h[3].i));
    const Columns xj(x_of(h[0].j), x_of(h[1].j), x_of(h[2].j), x_of(h[3].j));
    const V3 d{sub(xj.c[0], xi.c[0]), sub(xj.c[1], xi.c[1]), sub(xj.c[2], xi.c[2])};
    const __m256d len = _mm256_sqrt_pd(dot(d, d));
    const V3 n{div(d.x, len), div(d.y, len), div(d.z, len)};
    const __m256d axial = mul(ea, div(sub(len, l0), l0));

    const auto q_of = [&](Index e) {
        return _mm256_loadu_pd(s.q[static_cast<size_t>(e)].coeffs().data()); // x, y, z, w
    };
    const Columns qi(q_of(h[0].i), q_of(h[1].i), q_of(h[2].i), q_of(h[3].i));
    const Columns qj(q_of(h[0].j), q_of(h[1].j), q_of(h[2].j), q_of(h[3].j));
    const V3 qiv{qi.c[0], qi.c[1], qi.c[2]}, qjv{qj.c[0], qj.c[1], qj.c[2]};
    const __m256d qiw = qi.c[3], qjw = qj.c[3];
    const V3 phi_i = cross(n, rotate(qiv, qiw, a)), phi_j = cross(n, rotate(qjv, qjw, a));
    const __m256d nkb = neg(div(two_ei, len)), two = _mm256_set1_pd(2.0);
    const V3 mi{mul(nkb, add(mul(two, phi_i.x), phi_j.x)),
                mul(nkb, add(mul(two, phi_i.y), phi_j.y)),
                mul(nkb, add(mul(two, phi_i.z), phi_j.z))};
    const V3 mj{mul(nkb, add(phi_i.x, mul(two, phi_j.x))),
                mul(nkb, add(phi_i.y, mul(two, phi_j.y))),
                mul(nkb, add(phi_i.z, mul(two, phi_j.z)))};

    // rel = q_j * conj(q_i), in the order of Eigen's SSE quaternion product.
    const __m256d ax = qjv.x, ay = qjv.y, az = qjv.z, aw = qjw;
    const __m256d bx = neg(qiv.x), by = neg(qiv.y), bz = neg(qiv.z), bw = qiw;
    const V3 rel{sub(add(mul(aw, bx), mul(ay, bz)), sub(mul(az, by), mul(ax, bw))),
                 add(add(mul(aw, by), mul(ay, bw)), sub(mul(az, bx), mul(ax, bz))),
                 add(sub(mul(aw, bz), mul(ay, bx)), add(mul(az, bw), mul(ax, by)))};
    const __m256d rel_w = sub(sub(mul(aw, bw), mul(ay, by)), add(mul(az, bz), mul(ax, bx)));
    const __m256d sign = _mm256_blendv_pd(two, _mm256_set1_pd(-2.0),
                                          _mm256_cmp_pd(rel_w, _mm256_setzero_pd(), _CMP_LT_OQ));
    const V3 rv{mul(sign, rel.x), mul(sign, rel.y), mul(sign, rel.z)};
    const __m256d torsion = mul(div(gj, len), dot(rv, n));

    const V3 c = cross(d, V3{add(mi.x, mj.x), add(mi.y, mj.y), add(mi.z, mj.z)});
    const __m256d ll = mul(len, len), na = neg(axial);
    alignas(32) double lanes[9][4];
    _mm256_store_pd(lanes[0], add(mul(na, n.x), div(c.x, ll)));
    _mm256_store_pd(lanes[1], add(mul(na, n.y), div(c.y, ll)));
    _mm256_store_pd(lanes[2], add(mul(na, n.z), div(c.z, ll)));
    _mm256_store_pd(lanes[3], add(mi.x, mul(torsion, n.x)));
    _mm256_store_pd(lanes[4], add(mi.y, mul(torsion, n.y)));
    _mm256_store_pd(lanes[5], add(mi.z, mul(torsion, n.z)));
    _mm256_store_pd(lanes[6], sub(mj.x, mul(torsion, n.x)));
    _mm256_store_pd(lanes[7], sub(mj.y, mul(torsion, n.y)));
    _mm256_store_pd(lanes[8], sub(mj.z, mul(torsion, n.z)));
    for (int l = 0; l < 4; ++l) {
        Load& load = out[l];
        load.fj = Vec3(lanes[0][l], lanes[1][l], lanes[2][l]);
        load.mi = Vec3(lanes[3][l], lanes[4][l], lanes[5][l]);
        load.mj = Vec3(lanes[6][l], lanes[7][l], lanes[8][l]);
    }
    if constexpr (kCheckStrength) {
        const __m256d rb = _mm256_loadu_pd(&rb_[k0]);
        const __m256d r2 = mul(rb, rb);
        const __m256d inertia = mul(mul(_mm256_set1_pd(0.25 * kPi), r2), r2);
        const __m256d area = mul(_mm256_set1_pd(kPi), r2), polar = mul(two, inertia);
        const __m256d si = dot(mi, mi), sj = dot(mj, mj);
        const __m256d bend =
            _mm256_sqrt_pd(_mm256_blendv_pd(si, sj, _mm256_cmp_pd(si, sj, _CMP_LT_OQ)));
        const __m256d bending = div(mul(bend, rb), inertia);
        const __m256d sigma = add(div(axial, area), bending);
        const __m256d abs_t = _mm256_andnot_pd(_mm256_set1_pd(-0.0), torsion);
        const __m256d tau = div(mul(abs_t, rb), polar);
        if (criterion_ == FailureCriterion::VonMises) {
            const __m256d vm =
                _mm256_sqrt_pd(add(mul(sigma, sigma), mul(mul(_mm256_set1_pd(3.0), tau), tau)));
            const int over_mask =
                _mm256_movemask_pd(_mm256_cmp_pd(vm, _mm256_loadu_pd(&strength_[k0]), _CMP_GT_OQ));
            for (int l = 0; l < 4; ++l)
                if (over_mask & (1 << l)) over->push_back(k0 + l);
        } else if (criterion_ == FailureCriterion::AxialCoulombMohr) {
            for (int l = 0; l < 4; ++l)
                if (equivalent(criterion_, inverse_ratio_, kinematics(hot_[k0 + l], s),
                               rb_[k0 + l]) > strength_[k0 + l])
                    over->push_back(k0 + l);
        } else {
            alignas(32) double st[3][4];
            _mm256_store_pd(st[0], sigma);
            _mm256_store_pd(st[1], tau);
            _mm256_store_pd(st[2], bending);
            for (int l = 0; l < 4; ++l)
                if (coulomb_mohr({st[0][l], st[1][l], 0.0, st[2][l]}, inverse_ratio_) >
                    strength_[k0 + l])
                    over->push_back(k0 + l);
        }
    }
#else
    for (Index l = 0; l < 4; ++l)
        loads_of_one<kCheckStrength>(s, k0 + l, out + l, over);
#endif
}

template <bool kCheckStrength, class Out>
void CohesiveBeams::loads_of_list(const ElementState& s, const Index* list, Index n, Out out,
                                  std::vector<Index>* over) {
    Index m = 0;
    while (m < n) {
        const Index k = list[m];
        // Four consecutive intact beams go through the vector path.
        if (m + 4 <= n && list[m + 3] == k + 3 && !one_at_a_time_) {
            std::uint32_t broken4 = 1;
            std::memcpy(&broken4, &broken_[k], 4);
            if (broken4 == 0 && &out(m + 3) == &out(m) + 3) {
                loads_of_four<kCheckStrength>(s, k, &out(m), over);
                m += 4;
                continue;
            }
        }
        // A broken beam carries nothing: its own load stays zero (clear), but a halo
        // slot may still hold what the beam carried before it broke.
        if (!broken_[k])
            loads_of_one<kCheckStrength>(s, k, &out(m), over);
        else
            out(m) = Load{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
        ++m;
    }
}

// One parallel region and no barrier inside it (schedule_): each slot computes its
// halo, then chunk by chunk the beams it owns and the sums of the chunk's elements.
int CohesiveBeams::begin_forces() {
    const int threads = omp_get_max_threads();
    if (schedule_.threads != threads) {
        shares_.follow(threads);
        build_schedule(threads);
    }
    if (checks_as_it_goes())
        for (auto& over : over_)
            over.clear(); // keeps the capacity: no allocation per step
    return threads;
}

void CohesiveBeams::slot_forces(ElementState& s, int slot) {
    if (checks_as_it_goes())
        slot_work<true>(s, slot);
    else
        slot_work<false>(s, slot);
}

template <bool kCheckStrength> void CohesiveBeams::slot_work(ElementState& s, int slot) {
    const Schedule& sc = schedule_;
    const double start = omp_get_wtime();
    std::vector<Index>* over = kCheckStrength ? &over_[static_cast<size_t>(slot)] : nullptr;
    const Index h0 = sc.slot_halo[slot];
    loads_of_list<false>(
        s, sc.halo.data() + h0, sc.slot_halo[slot + 1] - h0,
        [&](Index m) -> Load& { return halo_load_[static_cast<size_t>(h0 + m)]; }, nullptr);
    for (Index c = sc.slot_chunk[slot]; c < sc.slot_chunk[slot + 1]; ++c) {
        const Index* list = sc.compute.data() + sc.chunk_beam[c];
        loads_of_list<kCheckStrength>(
            s, list, sc.chunk_beam[c + 1] - sc.chunk_beam[c],
            [&](Index m) -> Load& { return load_[static_cast<size_t>(list[m])]; }, over);
        for (Index e = sc.chunk_element[c]; e < sc.chunk_element[c + 1]; ++e) {
            Vec3 f = Vec3::Zero(), t = Vec3::Zero();
            for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
                const Index g = sc.gather[p];
                const Load& l = (g & 2) ? halo_load_[static_cast<size_t>(g >> 2)]
                                        : load_[static_cast<size_t>(g >> 2)];
                if (g & 1) {
                    f += l.fj;
                    t += l.mj;
                } else {
                    f -= l.fj;
                    t += l.mi;
                }
            }
            s.f[e] += f;
            s.torque[e] += t;
        }
    }
    shares_.record(slot, omp_get_wtime() - start);
}

void CohesiveBeams::end_forces(const ElementState& s) {
    // A new split costs about one call; the shares move only for a gain of 3 %.
    if (shares_.update()) build_schedule(schedule_.threads);
    if (breakable_ > 0 && criterion_ == FailureCriterion::ElementStress) find_element_overloads(s);
}

void CohesiveBeams::set_thread_shares(const std::vector<double>& shares) {
    shares_ = core::ThreadShares(static_cast<int>(shares.size()));
    shares_.set(shares);
    build_schedule(shares_.threads());
}

void CohesiveBeams::add_forces(ElementState& s) {
    const int slots = begin_forces();
#pragma omp parallel num_threads(slots)
    {
        // Should the runtime give fewer threads, each takes whole slots.
        const int nt = omp_get_num_threads();
        for (int slot = omp_get_thread_num(); slot < slots; slot += nt)
            slot_forces(s, slot);
    }
    end_forces(s);
}

std::vector<Index> CohesiveBeams::break_beams_of(const std::vector<unsigned char>& ends,
                                                 double time) {
    std::vector<Index> now;
    for (Index k = 0; k < size(); ++k)
        if (!broken_[k] && (ends[first()[k]] || ends[second()[k]])) {
            broken_[k] = 1;
            break_time_[k] = time;
            clear(k);
            now.push_back(k);
        }
    if (!now.empty()) ++broken_version_;
    return now;
}

std::vector<Index> CohesiveBeams::apply_failure(double time) {
    std::vector<Index> now;
    for (auto& over : over_) {
        for (const Index k : over) {
            if (broken_[k]) continue;
            broken_[k] = 1;
            break_time_[k] = time;
            clear(k);
            now.push_back(k);
        }
        over.clear();
    }
    std::sort(now.begin(), now.end()); // the slots' lists follow chunks, not beam index
    if (!now.empty()) ++broken_version_;
    return now;
}

void CohesiveBeams::clear(Index k) {
    load_[k] = Load{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    if (!sigma_vm_.empty()) sigma_vm_[k] = sigma_[k] = tau_[k] = 0.0;
}

double CohesiveBeams::strain_energy(const ElementState& s) const {
    // Each beam's energy on the threads, summed in beam order on one: the same bits
    // on any thread count.
    const Index nb = size();
    energy_.resize(hot_.size());
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < nb; ++k) {
        if (broken_[k]) continue;
        const Hot& b = hot_[k];
        const Kinematics m = kinematics(b, s);
        // Strain energy of the clamped-clamped beam for these end rotations.
        energy_[k] = 0.5 * m.axial * m.axial * b.l0 / b.ea +
                     m.kb * (m.phi_i.squaredNorm() + m.phi_i.dot(m.phi_j) + m.phi_j.squaredNorm()) +
                     0.5 * b.gj / m.len * m.psi * m.psi;
    }
    double total = 0.0;
    for (Index k = 0; k < nb; ++k)
        if (!broken_[k]) total += energy_[k];
    return total;
}

void CohesiveBeams::update_stress(const ElementState& s) {
    const Index nb = size();
    sigma_vm_.resize(hot_.size());
    sigma_.resize(hot_.size());
    tau_.resize(hot_.size());
    const bool other = criterion_ != FailureCriterion::VonMises;
    const bool by_elements = criterion_ == FailureCriterion::ElementStress;
    if (other) sigma_eq_.resize(hot_.size());
    if (by_elements) element_stresses(s); // from the last add_forces' loads
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < nb; ++k) {
        if (broken_[k]) {
            sigma_vm_[k] = sigma_[k] = tau_[k] = 0.0;
            if (other) sigma_eq_[k] = 0.0;
            continue;
        }
        const Kinematics m = kinematics(hot_[k], s);
        const Stress st = stress(m, rb_[k]);
        sigma_[k] = st.sigma;
        tau_[k] = st.tau;
        sigma_vm_[k] = st.von_mises;
        if (by_elements)
            sigma_eq_[k] = element_equivalent(k);
        else if (other)
            sigma_eq_[k] = equivalent(criterion_, inverse_ratio_, m, rb_[k]);
    }
}

void CohesiveBeams::restore_failure(std::vector<unsigned char> broken,
                                    std::vector<double> break_time) {
    if (broken.size() != broken_.size() || break_time.size() != break_time_.size())
        throw std::invalid_argument("restore_failure: wrong number of beams");
    // In place: the thermal network holds a view of broken_.
    std::copy(broken.begin(), broken.end(), broken_.begin());
    ++broken_version_;
    break_time_ = std::move(break_time);
    for (auto& over : over_)
        over.clear();
    for (Index k = 0; k < size(); ++k)
        if (broken_[k]) clear(k);
}

void CohesiveBeams::save(core::StateWriter& out) const {
    out.flags("broken", broken_);
    out.reals("break_time", break_time_);
    out.reals("youngs_modulus", e_);
    out.reals("strength", strength_);
    std::vector<double> l0(hot_.size());
    for (size_t k = 0; k < hot_.size(); ++k)
        l0[k] = hot_[k].l0;
    out.reals("rest_length", l0);
    if (!inverse_ratio_beam_.empty()) out.reals("inverse_compressive_ratio", inverse_ratio_beam_);
}

void CohesiveBeams::restore(const core::StateReader& in) {
    const std::vector<double> e = in.reals("youngs_modulus"), sf = in.reals("strength"),
                              l0 = in.reals("rest_length");
    if (e.size() != e_.size() || sf.size() != strength_.size() || l0.size() != hot_.size())
        throw std::runtime_error("restart: the checkpoint's beams do not match this scene");
    restore_failure(in.flags("broken"), in.reals("break_time"));
    for (Index b = 0; b < size(); ++b) {
        set_youngs_modulus(b, e[b]);
        set_strength(b, sf[b]);
        hot_[b].l0 = l0[b];
    }
    if (!inverse_ratio_beam_.empty()) {
        std::vector<double> r = in.reals("inverse_compressive_ratio");
        if (r.size() != inverse_ratio_beam_.size())
            throw std::runtime_error("restart: the checkpoint's beams do not match this scene");
        inverse_ratio_beam_ = std::move(r);
    }
}

std::size_t CohesiveBeams::memory_bytes() const {
    std::size_t n =
        capacity_bytes(hot_) + capacity_bytes(load_) + capacity_bytes(i_) + capacity_bytes(j_) +
        capacity_bytes(rb_) + capacity_bytes(e_) + capacity_bytes(nu_) + capacity_bytes(strength_) +
        capacity_bytes(break_time_) + capacity_bytes(sigma_vm_) + capacity_bytes(sigma_) +
        capacity_bytes(tau_) + capacity_bytes(sigma_eq_) + capacity_bytes(broken_) +
        capacity_bytes(halo_load_) + capacity_bytes(inc_.offset) + capacity_bytes(inc_.beam) +
        capacity_bytes(schedule_.slot_chunk) + capacity_bytes(schedule_.chunk_element) +
        capacity_bytes(schedule_.chunk_beam) + capacity_bytes(schedule_.compute) +
        capacity_bytes(schedule_.slot_halo) + capacity_bytes(schedule_.halo) +
        capacity_bytes(schedule_.gather) + capacity_bytes(element_volume_) +
        capacity_bytes(element_stress_) + capacity_bytes(element_eq_) +
        capacity_bytes(neighbourhood_stress_) + capacity_bytes(weighted_[0]) +
        capacity_bytes(weighted_[1]) + capacity_bytes(intact_offset_) + capacity_bytes(intact_) +
        capacity_bytes(neighbourhood_volume_) + capacity_bytes(inverse_ratio_beam_);
    for (const auto& over : over_)
        n += capacity_bytes(over);
    return n;
}

CohesiveBeams::Stiffness CohesiveBeams::stiffness(Index k) const {
    const double l = hot_[k].l0, e = e_[k];
    const Section c = section(rb_[k]);
    const double area = c.area, inertia = c.inertia;
    const double g = e / (2.0 * (1.0 + nu_[k]));
    return {e * area / l,
            12.0 * e * inertia / (l * l * l),
            6.0 * e * inertia / (l * l),
            4.0 * e * inertia / l,
            2.0 * e * inertia / l,
            g * 2.0 * inertia / l};
}

} // namespace abrade::mechanics
