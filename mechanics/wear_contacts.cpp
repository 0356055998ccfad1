#include "mechanics/wear_contacts.hpp"

#include <algorithm>
#include <numeric>
#include <optional>
#include <stdexcept>

#include <omp.h>

namespace abrade::mechanics {

WearContacts::WearContacts(std::vector<double> radius, ContactLaws laws)
    : radius_(std::move(radius)), laws_(std::move(laws)), pairs_(laws_.pairs.has_value()),
      plane_fn_(radius_.size(), 0.0), plane_fp_(radius_.size(), 0.0) {
    const double mean =
        std::accumulate(radius_.begin(), radius_.end(), 0.0) / static_cast<double>(radius_.size());
    skin_ = 0.3 * mean;
}

Index WearContacts::beam_between(Index i, Index j, const CohesiveBeams* beams) const {
    if (!beams) return -1;
    const core::Incidence& inc = beams->incidence();
    for (Index p = inc.offset[i]; p < inc.offset[i + 1]; ++p) {
        const Index k = inc.beam[p];
        if (beams->first()[k] == j || beams->second()[k] == j) return k;
    }
    return -1;
}

double WearContacts::contact_reach(Index i, Index j, Index p, const CohesiveBeams* beams) const {
    const double reach = radius_[i] + radius_[j];
    const Index b = entry_beam_[static_cast<size_t>(p)];
    if (b < 0) return reach;
    if (!beams->broken()[b]) return -1.0;
    return std::min(reach, beams->rest_length(b));
}

void WearContacts::rebuild(const std::vector<Vec3>& x, const CohesiveBeams* beams) {
    const core::NeighbourList old = std::move(list_);
    list_ = core::build_neighbour_list(x, radius_, skin_);
    entry_beam_.assign(list_.index.size(), -1);
    const auto n = static_cast<Index>(radius_.size());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
        for (Index p = list_.offset[i]; p < list_.offset[i + 1]; ++p)
            entry_beam_[static_cast<size_t>(p)] = beam_between(i, list_.index[p], beams);
    index_pairs(old, std::move(shear_));
}

namespace {
/// The entry of j in row i of a list (rows sorted), or -1.
Index entry_of(const core::NeighbourList& list, Index i, Index j) {
    const auto first = list.index.begin() + list.offset[i],
               last = list.index.begin() + list.offset[i + 1];
    const auto at = std::lower_bound(first, last, j);
    return at != last && *at == j ? static_cast<Index>(at - list.index.begin()) : -1;
}
} // namespace

void WearContacts::index_pairs(const core::NeighbourList& old, std::vector<Vec3> old_shear) {
    const auto n = static_cast<Index>(radius_.size());
    const size_t entries = list_.index.size();
    mirror_.assign(entries, -1);
    upper_.assign(static_cast<size_t>(n), 0);
    const bool history = laws_.pair_friction.has_value();
    if (history) shear_.assign(entries, Vec3::Zero());
    const bool carry = history && old_shear.size() == old.index.size() && !old.offset.empty();
    bool symmetric = true;
#pragma omp parallel for schedule(static) reduction(&& : symmetric)
    for (Index i = 0; i < n; ++i) {
        const Index first = list_.offset[i], last = list_.offset[i + 1];
        upper_[static_cast<size_t>(i)] = static_cast<Index>(
            std::upper_bound(list_.index.begin() + first, list_.index.begin() + last, i) -
            list_.index.begin());
        for (Index p = first; p < last; ++p) {
            const Index j = list_.index[p];
            const Index q = entry_of(list_, j, i);
            mirror_[static_cast<size_t>(p)] = q;
            symmetric = symmetric && q >= 0;
            // A pair still listed keeps its friction spring's stretch.
            if (carry && j > i)
                if (const Index o = entry_of(old, i, j); o >= 0)
                    shear_[static_cast<size_t>(p)] = old_shear[static_cast<size_t>(o)];
        }
    }
    if (!symmetric) throw std::logic_error("neighbour list: a pair is listed from one side only");
    cand_version_ = -1; // found at the next force evaluation
}

void WearContacts::find_candidates(const ElementState& s, const CohesiveBeams* beams) {
    const auto n = static_cast<Index>(radius_.size());
    cand_offset_.assign(static_cast<size_t>(n) + 1, 0);
    cand_upper_.assign(static_cast<size_t>(n), 0);
    cand_.clear();
    for (Index i = 0; i < n; ++i) {
        const Index upper = upper_[static_cast<size_t>(i)];
        cand_upper_[static_cast<size_t>(i)] = -1;
        for (Index p = list_.offset[i]; p < list_.offset[i + 1]; ++p) {
            const Index b = entry_beam_[static_cast<size_t>(p)];
            if (b >= 0 && !beams->broken()[b]) continue;
            if (p >= upper && cand_upper_[static_cast<size_t>(i)] < 0)
                cand_upper_[static_cast<size_t>(i)] = static_cast<Index>(cand_.size());
            cand_.push_back(p);
        }
        cand_offset_[static_cast<size_t>(i) + 1] = static_cast<Index>(cand_.size());
        if (cand_upper_[static_cast<size_t>(i)] < 0)
            cand_upper_[static_cast<size_t>(i)] = cand_offset_[static_cast<size_t>(i) + 1];
    }
    // Each candidate's pair in the buffers (its lower element's candidate), and the
    // pair's constants, computed as the kernel computed them each step.
    const size_t m = cand_.size();
    std::vector<Index> cand_of(list_.index.size(), -1);
    for (size_t c = 0; c < m; ++c)
        cand_of[static_cast<size_t>(cand_[c])] = static_cast<Index>(c);
    cand_pair_.resize(m);
    cand_j_.resize(m);
    for (size_t c = 0; c < m; ++c)
        cand_j_[c] = list_.index[cand_[c]];
    pair_.resize(m);
    term_.assign(m, 0);
    normal_term_.resize(m);
    if (!laws_.pair_friction) tangential_term_.resize(m); // the kinetic friction
    if (laws_.adhesion) adhesion_term_.resize(m);
    if (laws_.pair_friction) moment_term_.resize(m);
    if (laws_.pair_friction) friction_pair_.resize(m);
    const double k = laws_.normal.stiffness, zeta = laws_.normal.zeta;
    for (Index i = 0; i < n; ++i)
        for (Index c = cand_offset_[static_cast<size_t>(i)];
             c < cand_offset_[static_cast<size_t>(i) + 1]; ++c) {
            const auto cc = static_cast<size_t>(c);
            const Index p = cand_[cc];
            const bool lower = c >= cand_upper_[static_cast<size_t>(i)];
            cand_pair_[cc] =
                lower ? c : cand_of[static_cast<size_t>(mirror_[static_cast<size_t>(p)])];
            if (!lower) continue;
            const Index j = list_.index[p];
            PairConstants& q = pair_[cc];
            const double ri = radius_[i], rj = radius_[j];
            q.r_eff = ri * rj / (ri + rj);
            q.mass = s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]);
            q.damping = 2.0 * zeta * std::sqrt(k * q.mass);
            q.damping_t = laws_.pair_friction
                              ? 2.0 * laws_.pair_friction->zeta *
                                    std::sqrt(laws_.pair_friction->stiffness * q.mass)
                              : 0.0;
            if (laws_.pair_friction)
                friction_pair_[cc] = {contact_reach(i, j, p, beams), 1.0 / (ri + rj), q.damping,
                                      q.damping_t};
        }
    cand_version_ = beams ? beams->broken_version() : 0;
    cand_beams_ = beams;
    near_valid_ = false;
    if (laws_.pair_friction) {
        near_.assign(m, FrictionLane{});
        near_count_.assign(static_cast<size_t>(n), 0);
    }
}

void WearContacts::find_near(const ElementState& s, Index a, Index b) {
    const double margin = near_margin();
    // A pair that may be sticky pulls from its adhesion range on.
    const double pull = laws_.adhesion ? laws_.adhesion->range : 0.0;
    for (Index i = a; i < b; ++i) {
        const auto row = static_cast<size_t>(i);
        x_at_near_[row] = s.x[i];
        Index count = 0;
        const Index first = cand_upper_[row];
        for (Index c = first; c < cand_offset_[row + 1]; ++c) {
            const auto cc = static_cast<size_t>(c);
            const Index j = cand_j_[cc];
            const double reach = friction_pair_[cc].reach + pull * pair_[cc].r_eff + margin;
            Vec3& stretch = shear_[static_cast<size_t>(cand_[cc])];
            // A pair with a removed element stays in, its spring untouched, as the
            // kernel leaves it.
            if (removed(s.fixed[i]) || removed(s.fixed[j]) ||
                (s.x[j] - s.x[i]).squaredNorm() <= reach * reach)
                near_[static_cast<size_t>(first + count++)] = {i, j, c, &friction_pair_[cc],
                                                               &stretch};
            else
                stretch.setZero(); // apart: let go
        }
        near_count_[row] = count;
    }
}

void WearContacts::maybe_rebuild(const ElementState& s, const CohesiveBeams* beams) {
    double worst = 0.0;
    if (x_at_build_.size() == s.x.size()) {
        const Index n = s.size();
#pragma omp parallel for schedule(static) reduction(max : worst)
        for (Index i = 0; i < n; ++i)
            worst = std::max(worst, (s.x[i] - x_at_build_[i]).squaredNorm());
    } else {
        worst = kInf;
    }
    if (!past_half_skin(worst)) return;
    renew_list(s, beams);
}

void WearContacts::renew_list(const ElementState& s, const CohesiveBeams* beams) {
    rebuild(s.x, beams);
    x_at_build_ = s.x;
    ++rebuilds_;
}

void WearContacts::restore_list(std::vector<Vec3> x_at_build, long rebuilds,
                                const CohesiveBeams* beams) {
    x_at_build_ = std::move(x_at_build);
    rebuilds_ = rebuilds;
    if (pairs_ && x_at_build_.size() == radius_.size()) rebuild(x_at_build_, beams);
}

void WearContacts::save(core::StateWriter& out) const {
    out.vectors("position_at_rebuild", x_at_build_);
    out.count("rebuilds", rebuilds_);
    if (!laws_.pair_friction) return;
    std::vector<int> first, second;
    std::vector<Vec3> stretch;
    for (const Shear& sh : shears()) {
        first.push_back(static_cast<int>(sh.i));
        second.push_back(static_cast<int>(sh.j));
        stretch.push_back(sh.stretch);
    }
    out.ints("shear_first", first);
    out.ints("shear_second", second);
    out.vectors("shear_stretch", stretch);
}

void WearContacts::restore(const core::StateReader& in) {
    restore_list(in.vectors("position_at_rebuild"), in.count("rebuilds"), restore_beams_);
    if (!laws_.pair_friction) return;
    const std::vector<int> first = in.ints("shear_first"), second = in.ints("shear_second");
    const std::vector<Vec3> stretch = in.vectors("shear_stretch");
    if (first.size() != second.size() || first.size() != stretch.size())
        throw std::runtime_error("restart: the checkpoint's friction springs do not match");
    for (size_t k = 0; k < first.size(); ++k) {
        const Index p = list_.offset.empty() ? -1 : entry_of(list_, first[k], second[k]);
        if (p < 0) throw std::runtime_error("restart: a friction spring's pair is not in the list");
        shear_[static_cast<size_t>(p)] = stretch[k];
    }
}

std::vector<WearContacts::Shear> WearContacts::shears() const {
    std::vector<Shear> out;
    if (!laws_.pair_friction || list_.offset.empty()) return out;
    const auto n = static_cast<Index>(radius_.size());
    for (Index i = 0; i < n; ++i)
        for (Index p = upper_[static_cast<size_t>(i)]; p < list_.offset[i + 1]; ++p)
            if (!shear_[static_cast<size_t>(p)].isZero())
                out.push_back({i, list_.index[p], shear_[static_cast<size_t>(p)]});
    return out;
}

namespace {
enum Term : unsigned char { kNormal = 1, kTangential = 2, kAdhesion = 4, kMoment = 8 };
} // namespace

// Inlined into the force loop: a call per element cost 30 % of the kernel.
[[gnu::always_inline]] inline unsigned char
WearContacts::pair_terms(const ElementState& s, Index i, Index c,
                         const std::vector<unsigned char>& third, const CohesiveBeams* beams,
                         PairTerms& t) {
    const NormalSpringDashpot& normal = laws_.normal;
    const Adhesion* adhesion = laws_.adhesion ? &*laws_.adhesion : nullptr;
    const auto e = static_cast<size_t>(c);
    const Index p = cand_[e];
    const Index j = cand_j_[e];
    const double reach = contact_reach(i, j, p, beams);
    if (reach < 0 || removed(s.fixed[j])) return 0;
    const double ri = radius_[i], rj = radius_[j];
    // Adhesion reaches range * R_eff past touching; without it nothing does.
    const double range = adhesion ? adhesion->range : 0.0;
    const Vec3 d = s.x[j] - s.x[i];
    const double dist = d.norm();
    const PairConstants& q = pair_[e];
    const double r_eff = q.r_eff;
    if (dist - (ri + rj) >= range * r_eff) return 0;
    const double gap = dist - reach;
    const bool sticky = adhesion && (third[i] || third[j]);
    if (gap >= 0 && !(sticky && gap < range * r_eff)) return 0;
    const Vec3 nij = d / dist; // from i to j
    unsigned char terms = 0;
    if (gap < 0) {
        const double vn = (s.v[j] - s.v[i]).dot(nij); // > 0 separating
        const double fn = normal.force_damped(gap, q.damping, vn);
        t.normal = fn * nij;
        terms |= kNormal;
        if (third[i] || third[j]) {
            // Low friction between elements where a third-body element takes part.
            const Vec3 vt = (s.v[j] - s.v[i]) - vn * nij;
            const double vt_norm = vt.norm();
            if (vt_norm > 0) {
                t.tangential = laws_.pairs->friction(fn, vt, vt_norm);
                terms |= kTangential;
            }
        }
    }
    if (sticky && gap < range * r_eff) {
        t.adhesion = adhesion->gamma * normal.stiffness * r_eff * nij;
        terms |= kAdhesion;
    }
    return terms;
}

template <class Block>
[[gnu::always_inline]] inline void WearContacts::push_pairs(const ElementState& s, Index i,
                                                            Index c0, Index c1,
                                                            const std::vector<unsigned char>& third,
                                                            FrictionBuffer& buf, Block&& block) {
    const PairFriction& law = *laws_.pair_friction;
    const bool adhesion = laws_.adhesion.has_value();
    // With no third body in the scene (the call's any_third_), no pair reads it.
    const bool third_i = any_third_ && third[i];
    const double xi = s.x[i][0], yi = s.x[i][1], zi = s.x[i][2];
    // Plain pointers: through the members the compiler read them again after each
    // store.
    const Index* const cand_j = cand_j_.data();
    const Index* const entry = cand_.data();
    const FrictionPair* const pairs = friction_pair_.data();
    Vec3* const shear = shear_.data();
    const unsigned char* const fixed = s.fixed.data();
    const unsigned char* const third_of = third.data();
    const Vec3* const x = s.x.data();
    FrictionLanes& lanes = buf.lanes;
    for (Index c = c0; c < c1; ++c) {
        const Index j = cand_j[c];
        if (removed(fixed[j])) continue;
        const bool third_body = third_i || (any_third_ && third_of[j]);
        const bool sticky = adhesion && third_body;
        Vec3& stretch = shear[entry[c]];
        const FrictionPair& q = pairs[c];
        if (!sticky) {
            // A pair clearly apart is what the law would make of it (no terms, its
            // spring let go) without going through it: only pairs within a hair of
            // touching reach the law, which decides exactly. A third of the
            // candidates, in a packed body.
            const double dx = x[j][0] - xi, dy = x[j][1] - yi, dz = x[j][2] - zi;
            if (dx * dx + dy * dy + dz * dz > q.reach * q.reach * (1.0 + 1e-9)) {
                stretch.setZero();
                continue;
            }
        }
        const int k = lanes.count++;
        lanes.lane[k] = {i, j, c, &q, &stretch};
        lanes.mu[k] = third_body ? law.mu_third : law.mu_grain;
        if (sticky) buf.sticky |= 1u << k;
        if (lanes.count == kFrictionLanes) {
            block(buf);
            lanes.count = 0;
            buf.sticky = 0;
        }
    }
}

template <class Block>
[[gnu::always_inline]] inline void WearContacts::push_near(const ElementState& s, Index i, Index b,
                                                           bool crossing,
                                                           const std::vector<unsigned char>& third,
                                                           FrictionBuffer& buf, Block&& block) {
    const PairFriction& law = *laws_.pair_friction;
    const bool adhesion = laws_.adhesion.has_value();
    const bool third_i = any_third_ && third[i];
    const unsigned char* const fixed = s.fixed.data();
    const unsigned char* const third_of = third.data();
    const auto row = static_cast<size_t>(i);
    const FrictionLane* const near = near_.data() + cand_upper_[row];
    FrictionLanes& lanes = buf.lanes;
    for (Index k = 0; k < near_count_[row]; ++k) {
        const FrictionLane& p = near[k];
        // Rows are sorted: from the first pair into later ranges on, all cross.
        if (!crossing && p.j >= b) break;
        if (crossing && p.j < b) continue;
        if (removed(fixed[p.j])) continue;
        const bool third_body = third_i || (any_third_ && third_of[p.j]);
        const int l = lanes.count++;
        lanes.lane[l] = p;
        lanes.mu[l] = third_body ? law.mu_third : law.mu_grain;
        if (adhesion && third_body) buf.sticky |= 1u << l;
        if (lanes.count == kFrictionLanes) {
            block(buf);
            lanes.count = 0;
            buf.sticky = 0;
        }
    }
}

FrictionRow WearContacts::friction_row() const {
    const double kt = laws_.pair_friction->stiffness;
    return {laws_.normal.stiffness, kt, 1.0 / kt, dt_};
}

template <class Emit>
[[gnu::always_inline]] inline void
WearContacts::friction_emit(const ElementState& s, const FrictionRow& row,
                            const FrictionBuffer& buf, Emit&& emit) {
    const FrictionLanes& lanes = buf.lanes;
    FrictionOut out;
    PairTerms t;
    friction_block(row, lanes, s.x.data(), s.v.data(), s.w.data(), radius_.data(), out);
    for (int k = 0; k < lanes.count; ++k) {
        const FrictionLane& p = lanes.lane[k];
        const auto e = static_cast<size_t>(p.cand);
        const Index i = p.i, j = p.j;
        unsigned char terms = 0;
        if (out.touching & (1u << k)) {
            t.normal = Vec3(out.normal[0][k], out.normal[1][k], out.normal[2][k]);
            t.moment = Vec3(out.moment[0][k], out.moment[1][k], out.moment[2][k]);
            terms = kNormal | kMoment;
        }
        if (buf.sticky & (1u << k)) {
            // The pull of a sticky pair, touching or within its range.
            const Adhesion& adhesion = *laws_.adhesion;
            const double r_eff = pair_[e].r_eff, pull_range = adhesion.range * r_eff;
            if (out.dist[k] - (radius_[i] + radius_[j]) < pull_range && out.gap[k] < pull_range) {
                const Vec3 nij(out.n[0][k], out.n[1][k], out.n[2][k]);
                t.adhesion = adhesion.gamma * laws_.normal.stiffness * r_eff * nij;
                terms |= kAdhesion;
            }
        }
        emit(i, p.cand, terms, t);
    }
}

namespace {
/// A pair's terms added to its lower element (sign 1: f -= fn n_ij ...) or to its
/// upper one (the exact negations), in the order the sums have always taken them.
template <bool Lower>
[[gnu::always_inline]] inline void add_terms(unsigned char terms, const Vec3& normal,
                                             const Vec3& tangential, const Vec3& adhesion,
                                             const Vec3& moment, double r, Vec3& f, Vec3& torque) {
    if constexpr (Lower) {
        if (terms & kNormal) f -= normal;
        if (terms & kTangential) f += tangential;
        if (terms & kAdhesion) f += adhesion;
    } else {
        if (terms & kNormal) f += normal;
        if (terms & kTangential) f -= tangential;
        if (terms & kAdhesion) f -= adhesion;
    }
    if (terms & kMoment) torque += r * moment;
}
} // namespace

void WearContacts::add_block(ElementState& s, const FrictionRow& row, const FrictionBuffer& buf) {
    const Vec3 none = Vec3::Zero();
    // A pair's terms added to both of its elements.
    const auto add_both = [&](Index i, Index cand, unsigned char terms, const PairTerms& pt) {
        if (!terms) return;
        const Index j = cand_j_[static_cast<size_t>(cand)];
        add_terms<true>(terms, pt.normal, none, pt.adhesion, pt.moment, radius_[i], fc_[i],
                        s.torque[i]);
        add_terms<false>(terms, pt.normal, none, pt.adhesion, pt.moment, radius_[j], fc_[j],
                         s.torque[j]);
    };
#if defined(__AVX2__)
    if (!buf.sticky) {
        // Without a sticky lane the block's forces go from the registers to the
        // elements: the same additions in the same order as add_terms (f -= normal,
        // torque += r * moment on i; f += normal, torque += r * moment on j), lane
        // after lane, without the round trip through FrictionOut and PairTerms.
        if (pair_friction_wide())
            friction_add_avx512(row, buf.lanes, s.x.data(), s.v.data(), s.w.data(), radius_.data(),
                                fc_.data(), s.torque.data());
        else
            friction_add_avx2(row, buf.lanes, s.x.data(), s.v.data(), s.w.data(), radius_.data(),
                              fc_.data(), s.torque.data());
        return;
    }
#endif
    friction_emit(s, row, buf, add_both);
}

[[gnu::always_inline]] inline Vec3
WearContacts::plane_force(const ElementState& s, Index i, const std::vector<unsigned char>& third) {
    const NormalSpringDashpot& normal = laws_.normal;
    const Adhesion* adhesion = laws_.adhesion ? &*laws_.adhesion : nullptr;
    const double k = normal.stiffness;
    Vec3 f = Vec3::Zero();
    const double ri = radius_[i];
    plane_fn_[i] = 0.0;
    plane_fp_[i] = 0.0;
    if (removed(s.fixed[i]) || !laws_.plane) return f;
    for (const Workpiece& w : laws_.plane->planes) {
        const double gap = w.gap(s.x[i], ri);
        const double fn = gap < 0 ? normal.force(gap, s.mass[i], s.v[i].dot(w.normal)) : 0.0;
        if (adhesion && third[i] && gap < adhesion->range * ri)
            f -= (adhesion->gamma_plane * k * ri) * w.normal;
        f += fn * w.normal;
        plane_fn_[i] += fn;
        if (friction_on_ && laws_.friction && fn > 0) {
            f += laws_.friction->force(fn, third[i], w);
            plane_fp_[i] += laws_.friction->coefficient(third[i], w) * fn * w.speed;
        }
    }
    return f;
}

void WearContacts::first_pass(const ElementState& s, Index a, Index b,
                              const std::vector<unsigned char>& third, const CohesiveBeams* beams) {
    for (Index i = a; i < b; ++i)
        fc_[i] = plane_force(s, i, third);
    if (!pairs_) return;
    PairTerms t;
    const auto keep = [&](Index, Index c, unsigned char terms, const PairTerms& pt) {
        const auto e = static_cast<size_t>(c);
        term_[e] = terms;
        if (terms & kNormal) normal_term_[e] = pt.normal;
        if (terms & kTangential) tangential_term_[e] = pt.tangential;
        if (terms & kAdhesion) adhesion_term_[e] = pt.adhesion;
        if (terms & kMoment) moment_term_[e] = pt.moment;
    };
    // Pair friction's pairs stream through the law a block at a time across the rows
    // (one row holds a pair or two into later ranges: a block a row left most lanes
    // empty, and the thread with the most such pairs kept the others waiting at the
    // barrier after this pass). Each pair's terms go to its own slots, in any order.
    const std::optional<FrictionRow> law =
        laws_.pair_friction ? std::optional(friction_row()) : std::nullopt;
    FrictionBuffer buf;
    const auto block = [&](const FrictionBuffer& full) { friction_emit(s, *law, full, keep); };
    for (Index i = a; i < b; ++i) {
        const auto row = static_cast<size_t>(i);
        const bool gone = removed(s.fixed[i]);
        // The row's pairs into later ranges: its last candidates.
        Index cross = cand_offset_[row + 1];
        while (cross > cand_upper_[row] && cand_j_[static_cast<size_t>(cross) - 1] >= b)
            --cross;
        for (Index c = cross; c < cand_offset_[row + 1]; ++c)
            term_[static_cast<size_t>(c)] = 0;
        if (gone) continue;
        if (law) {
            if (cross < cand_offset_[row + 1]) {
                if (near_on_)
                    push_near(s, i, b, true, third, buf, block);
                else
                    push_pairs(s, i, cross, cand_offset_[row + 1], third, buf, block);
            }
            continue;
        }
        for (Index c = cross; c < cand_offset_[row + 1]; ++c) {
            const unsigned char terms = pair_terms(s, i, c, third, beams, t);
            if (terms) keep(i, c, terms, t);
        }
    }
    if (buf.lanes.count) block(buf);
}

void WearContacts::friction_rows(ElementState& s, Index a, Index b,
                                 const std::vector<unsigned char>& third) {
    const Vec3 none = Vec3::Zero();
    // Pair friction's pairs within [a, b) stream through the law a block (eight pairs) at a time,
    // across rows, in row order (each element's terms keep their order: its pairs
    // with lower elements, then its own row). A row is finished (its pairs into
    // later ranges from the buffers, then its sum into s.f) once every pair of the
    // rows up to it has been added, at the next block or right away.
    const FrictionRow law = friction_row();
    FrictionBuffer buf;
    std::vector<Index> waiting; // (per call: threads run this at once)
    waiting.reserve(64);
    const auto finish = [&](Index i) {
        const auto row = static_cast<size_t>(i);
        if (!removed(s.fixed[i]))
            for (Index c = cross_[row]; c < cand_offset_[row + 1]; ++c) {
                const auto e = static_cast<size_t>(c);
                const unsigned char terms = term_[e];
                if (terms)
                    add_terms<true>(terms, normal_term_[e], none,
                                    terms & kAdhesion ? adhesion_term_[e] : none, moment_term_[e],
                                    radius_[i], fc_[i], s.torque[i]);
            }
        s.f[i] += fc_[i];
    };
    const auto block = [&](const FrictionBuffer& full) {
        add_block(s, law, full);
        for (const Index r : waiting)
            finish(r);
        waiting.clear();
    };
    for (Index i = a; i < b; ++i) {
        const auto row = static_cast<size_t>(i);
        const Index end = cand_offset_[row + 1];
        Index cross = cand_upper_[row];
        if (cross < end && cand_j_[static_cast<size_t>(end) - 1] < b)
            cross = end; // the whole row within the range (rows are sorted)
        while (cross < end && cand_j_[static_cast<size_t>(cross)] < b)
            ++cross;
        cross_[row] = cross;
        if (!removed(s.fixed[i]) && cand_upper_[row] < cross) {
            if (near_on_)
                push_near(s, i, b, false, third, buf, block);
            else
                push_pairs(s, i, cand_upper_[row], cross, third, buf, block);
        }
        if (buf.lanes.count)
            waiting.push_back(i);
        else
            finish(i);
    }
    if (buf.lanes.count) block(buf);
    for (const Index r : waiting)
        finish(r);
}

void WearContacts::second_pass(ElementState& s, Index a, Index b,
                               const std::vector<unsigned char>& third,
                               const CohesiveBeams* beams) {
    const Vec3 none = Vec3::Zero();
    Vec3 no_torque = Vec3::Zero();
    const bool torques = laws_.pair_friction.has_value();
    if (pairs_)
        // First the pairs from earlier ranges (each row's lowest entries), from the
        // buffers.
        for (Index j = a; j < b; ++j) {
            const auto row = static_cast<size_t>(j);
            if (removed(s.fixed[j])) continue;
            Vec3& torque = torques ? s.torque[j] : no_torque;
            for (Index c = cand_offset_[row]; c < cand_upper_[row]; ++c) {
                if (cand_j_[static_cast<size_t>(c)] >= a) break;
                const auto e = static_cast<size_t>(cand_pair_[static_cast<size_t>(c)]);
                const unsigned char terms = term_[e];
                if (!terms) continue;
                add_terms<false>(
                    terms, normal_term_[e], terms & kTangential ? tangential_term_[e] : none,
                    terms & kAdhesion ? adhesion_term_[e] : none,
                    terms & kMoment ? moment_term_[e] : none, radius_[j], fc_[j], torque);
            }
        }
    if (pairs_ && laws_.pair_friction) {
        friction_rows(s, a, b, third);
        return;
    }
    PairTerms t;
    for (Index i = a; i < b; ++i) {
        const auto row = static_cast<size_t>(i);
        if (pairs_ && !removed(s.fixed[i])) {
            Vec3& ti = torques ? s.torque[i] : no_torque;
            const double ri = radius_[i];
            for (Index c = cand_upper_[row]; c < cand_offset_[row + 1]; ++c) {
                const auto e = static_cast<size_t>(c);
                const Index j = cand_j_[e];
                if (j >= b) { // evaluated in the first pass
                    const unsigned char terms = term_[e];
                    if (terms)
                        add_terms<true>(terms, normal_term_[e],
                                        terms & kTangential ? tangential_term_[e] : none,
                                        terms & kAdhesion ? adhesion_term_[e] : none,
                                        terms & kMoment ? moment_term_[e] : none, ri, fc_[i], ti);
                    continue;
                }
                const unsigned char terms = pair_terms(s, i, c, third, beams, t);
                if (!terms) continue;
                add_terms<true>(terms, t.normal, t.tangential, t.adhesion, t.moment, ri, fc_[i],
                                ti);
                Vec3& tj = torques ? s.torque[j] : no_torque;
                add_terms<false>(terms, t.normal, t.tangential, t.adhesion, t.moment, radius_[j],
                                 fc_[j], tj);
            }
        }
        // Every term of element i is in: the lower ones came before.
        s.f[i] += fc_[i];
    }
}

void WearContacts::add_forces(ElementState& s, const std::vector<unsigned char>& third,
                              const CohesiveBeams* beams, const RangeWork* work) {
    const Index n = s.size();
    const int threads = omp_get_max_threads();
    shares_.follow(threads);
    const bool first_list = pairs_ && x_at_build_.size() != s.x.size();
    const auto stale_candidates = [&] {
        return pairs_ && (cand_version_ < 0 || cand_beams_ != beams ||
                          (beams && beams->broken_version() != cand_version_));
    };
    // A list or candidates found now read the positions: the work before first.
    bool before_done = false;
    if (work && (first_list || stale_candidates())) {
        work->before(0, n);
        before_done = true;
    }
    if (first_list) renew_list(s, beams);
    const auto refresh = [&] {
        if (stale_candidates()) find_candidates(s, beams);
    };
    refresh();
    fc_.resize(static_cast<size_t>(n));
    if (laws_.pair_friction) {
        cross_.resize(static_cast<size_t>(n));
        any_third_ = std::any_of(third.begin(), third.end(), [](unsigned char t) { return t; });
    }
    near_on_ = near_allowed_ && laws_.pair_friction.has_value();
    if (near_on_)
        x_at_near_.resize(static_cast<size_t>(n));
    else
        near_valid_ = false; // moves are measured only while the near pairs are in use
    worst_.assign(static_cast<size_t>(threads), 0.0);
    worst_near_.assign(static_cast<size_t>(threads), 0.0);
    check_time_.assign(static_cast<size_t>(threads), 0.0);
    const auto cost = [&](Index i) { return row_cost(i); };
    // One parallel region: each thread checks how far its own elements moved since
    // the list was built, and, once all have (one barrier), computes their forces
    // unless some element moved past half the skin. Then, rarely, the list is rebuilt
    // outside and the forces computed in a second region. (Two regions every call
    // cost a tenth of this kernel on two threads.)
    const Index align = work ? std::max<Index>(work->align, 1) : 1;
    const auto first = [&](int t) {
        const Index at = core::split_at(n, shares_.before(t), cost);
        return t == threads ? at : at / align * align;
    };
    bool stale = false;
    const bool middle = work && work->middle;
    bool middle_done = false;
    const auto pass = [&](bool check) {
        const bool run_middle = middle && !middle_done;
        bool found_near = false;
#pragma omp parallel num_threads(threads)
        {
            const int nt = omp_get_num_threads(), me = omp_get_thread_num();
            // Each thread's share follows its time for all it does here, the work
            // before and after the forces included (the integrator's ranges follow
            // the same split).
            if (work && !before_done)
                for (int t = me; t < threads; t += nt) {
                    const double start = omp_get_wtime();
                    work->before(first(t), first(t + 1));
                    check_time_[static_cast<size_t>(t)] = omp_get_wtime() - start;
                }
            if (check)
                for (int t = me; t < threads; t += nt) {
                    const double start = omp_get_wtime();
                    const Index last = first(t + 1);
                    double worst = 0.0, worst_near = 0.0;
                    if (near_on_)
                        for (Index i = first(t); i < last; ++i) {
                            worst = std::max(worst, (s.x[i] - x_at_build_[i]).squaredNorm());
                            worst_near =
                                std::max(worst_near, (s.x[i] - x_at_near_[i]).squaredNorm());
                        }
                    else
                        for (Index i = first(t); i < last; ++i)
                            worst = std::max(worst, (s.x[i] - x_at_build_[i]).squaredNorm());
                    worst_[static_cast<size_t>(t)] = worst;
                    worst_near_[static_cast<size_t>(t)] = worst_near;
                    check_time_[static_cast<size_t>(t)] += omp_get_wtime() - start;
                }
            if (check || (run_middle && nt > 1)) {
#pragma omp barrier
            }
            if (run_middle)
                for (int t = me; t < threads; t += nt)
                    work->middle(t);
            if (check && past_half_skin(*std::max_element(worst_.begin(), worst_.end()))) {
                if (me == 0) stale = true;
            } else {
                // Every thread reads the same figures (after the barrier): all find
                // their rows' near pairs again, or none.
                const bool find =
                    near_on_ &&
                    (!near_valid_ ||
                     past_half_margin(*std::max_element(worst_near_.begin(), worst_near_.end())));
                if (me == 0 && find) found_near = true;
                for (int t = me; t < threads; t += nt) {
                    const double start = omp_get_wtime();
                    if (find) find_near(s, first(t), first(t + 1));
                    first_pass(s, first(t), first(t + 1), third, beams);
                    check_time_[static_cast<size_t>(t)] += omp_get_wtime() - start;
                }
                if ((pairs_ || run_middle) && nt > 1) {
#pragma omp barrier
                }
                for (int t = me; t < threads; t += nt) {
                    const double start = omp_get_wtime();
                    second_pass(s, first(t), first(t + 1), third, beams);
                    if (work) work->after(first(t), first(t + 1));
                    shares_.record(t,
                                   check_time_[static_cast<size_t>(t)] + omp_get_wtime() - start);
                }
            }
        }
        middle_done = true;
        // Found in this pass (or still valid) unless the list turned out stale.
        if (near_on_ && !(check && stale)) near_valid_ = true;
        if (found_near) ++near_finds_;
    };
    pass(pairs_);
    before_done = true;
    if (stale) {
        renew_list(s, beams);
        refresh();
        std::fill(worst_.begin(), worst_.end(), 0.0);
        std::fill(check_time_.begin(), check_time_.end(), 0.0);
        pass(false);
    }
    shares_.update();
}

void WearContacts::element_ranges(std::vector<Index>& out) const {
    out.clear();
    const auto n = static_cast<Index>(radius_.size());
    if (fc_.size() != radius_.size() || (pairs_ && list_.offset.empty())) return;
    const auto cost = [&](Index i) { return row_cost(i); };
    for (int t = 0; t <= shares_.threads(); ++t)
        out.push_back(core::split_at(n, shares_.before(t), cost));
}

void WearContacts::set_thread_shares(const std::vector<double>& shares) {
    shares_ = core::ThreadShares(static_cast<int>(shares.size()));
    shares_.set(shares);
}

double WearContacts::elastic_energy(const ElementState& s, const CohesiveBeams* beams) {
    if (pairs_) maybe_rebuild(s, beams);
    return stored_energy(s, beams);
}

double WearContacts::stored_energy(const ElementState& s, const CohesiveBeams* beams) const {
    return stored(s, beams).energy;
}

WearContacts::Stored WearContacts::stored(const ElementState& s, const CohesiveBeams* beams) const {
    const double k = laws_.normal.stiffness;
    Stored out;
    const auto deeper = [&out](double depth, Index i, Index j) {
        if (depth > out.depth) out.depth = depth, out.i = i, out.j = j;
    };
    if (laws_.plane)
        for (const Workpiece& w : laws_.plane->planes)
            for (Index i = 0; i < s.size(); ++i) {
                const double overlap = -w.gap(s.x[i], radius_[i]);
                if (overlap > 0 && !removed(s.fixed[i])) {
                    out.energy += 0.5 * k * overlap * overlap;
                    deeper(overlap / radius_[i], i, -1);
                }
            }
    for (const Touch& t : touching_pairs(s, beams)) {
        out.energy += 0.5 * k * t.overlap * t.overlap;
        deeper(t.overlap / std::min(radius_[t.i], radius_[t.j]), t.i, t.j);
    }
    if (laws_.pair_friction)
        for (const Shear& sh : shears())
            out.energy += 0.5 * laws_.pair_friction->stiffness * sh.stretch.squaredNorm();
    return out;
}

std::vector<WearContacts::Touch> WearContacts::touching_pairs(const ElementState& s,
                                                              const CohesiveBeams* beams) const {
    std::vector<Touch> out;
    if (!pairs_ || list_.offset.empty()) return out;
    const Index n = s.size();
    // Each pair once, from its lower element's row (its entries from upper_ on, in
    // row order); the square root only for a pair within a hair of touching (what
    // decides is the overlap, computed as always).
    for (Index i = 0; i < n; ++i) {
        if (removed(s.fixed[i])) continue;
        for (Index p = upper_[static_cast<size_t>(i)]; p < list_.offset[i + 1]; ++p) {
            const Index j = list_.index[p];
            const double reach = contact_reach(i, j, p, beams);
            if (reach < 0 || removed(s.fixed[j])) continue;
            const Vec3 d = s.x[j] - s.x[i];
            if (d.squaredNorm() > reach * reach * (1.0 + 1e-9)) continue;
            const double overlap = reach - d.norm();
            if (overlap > 0)
                out.push_back({i, j, overlap, radius_[i] * radius_[j] / (radius_[i] + radius_[j])});
        }
    }
    return out;
}

std::vector<double> WearContacts::plane_forces(const ElementState& s) const {
    std::vector<double> out;
    if (!laws_.plane) return out;
    for (const Workpiece& w : laws_.plane->planes) {
        double sum = 0.0;
        for (Index i = 0; i < s.size(); ++i) {
            const double gap = w.gap(s.x[i], radius_[i]);
            if (gap < 0 && !removed(s.fixed[i]))
                sum += laws_.normal.force(gap, s.mass[i], s.v[i].dot(w.normal));
        }
        out.push_back(sum);
    }
    return out;
}

double WearContacts::touching_area() const {
    double a = 0.0;
    for (size_t i = 0; i < plane_fn_.size(); ++i)
        if (plane_fn_[i] > 0) a += kPi * radius_[i] * radius_[i];
    return a;
}

Index WearContacts::touching() const {
    Index count = 0;
    for (const double fn : plane_fn_)
        if (fn > 0) ++count;
    return count;
}

} // namespace abrade::mechanics
