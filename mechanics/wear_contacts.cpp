#include "mechanics/wear_contacts.hpp"

#include <algorithm>
#include <numeric>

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
    list_ = core::build_neighbour_list(x, radius_, skin_);
    entry_beam_.assign(list_.index.size(), -1);
    const auto n = static_cast<Index>(radius_.size());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
        for (Index p = list_.offset[i]; p < list_.offset[i + 1]; ++p)
            entry_beam_[static_cast<size_t>(p)] = beam_between(i, list_.index[p], beams);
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
}

void WearContacts::restore(const core::StateReader& in) {
    restore_list(in.vectors("position_at_rebuild"), in.count("rebuilds"), restore_beams_);
}

// Inlined into the force loop: a call per element cost 30 % of the kernel.
[[gnu::always_inline]] inline Vec3 WearContacts::force_on(const ElementState& s, Index i,
                                                          const std::vector<unsigned char>& third,
                                                          const CohesiveBeams* beams) {
    const NormalSpringDashpot& normal = laws_.normal;
    const Adhesion* adhesion = laws_.adhesion ? &*laws_.adhesion : nullptr;
    const double k = normal.stiffness;
    Vec3 f = Vec3::Zero();
    const double ri = radius_[i];
    plane_fn_[i] = 0.0;
    plane_fp_[i] = 0.0;
    if (removed(s.fixed[i])) return f;
    if (laws_.plane)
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
    if (pairs_) {
        const PairContact& pair = *laws_.pairs;
        // Adhesion reaches range * R_eff past touching; without it nothing does.
        const double range = adhesion ? adhesion->range : 0.0;
        for (Index p = list_.offset[i]; p < list_.offset[i + 1]; ++p) {
            const Index j = list_.index[p];
            // Most listed pairs are joined by an intact beam: skip them first.
            const double reach = contact_reach(i, j, p, beams);
            if (reach < 0 || removed(s.fixed[j])) continue;
            const double rj = radius_[j];
            const Vec3 d = s.x[j] - s.x[i];
            const double dist = d.norm();
            const double r_eff = ri * rj / (ri + rj);
            if (dist - (ri + rj) >= range * r_eff) continue;
            const double gap = dist - reach;
            const bool sticky = adhesion && (third[i] || third[j]);
            if (gap >= 0 && !(sticky && gap < range * r_eff)) continue;
            const Vec3 nij = d / dist; // from i to j
            if (gap < 0) {
                const double m = s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]);
                const double vn = (s.v[j] - s.v[i]).dot(nij); // > 0 separating
                const double fn = normal.force(gap, m, vn);
                f -= fn * nij;
                // Low friction between elements where a third-body element takes part.
                if (third[i] || third[j]) {
                    const Vec3 vt = (s.v[j] - s.v[i]) - vn * nij;
                    const double vt_norm = vt.norm();
                    if (vt_norm > 0) f += pair.friction(fn, vt, vt_norm);
                }
            }
            if (sticky && gap < range * r_eff) f += adhesion->gamma * k * r_eff * nij;
        }
    }
    return f;
}

void WearContacts::add_forces(ElementState& s, const std::vector<unsigned char>& third,
                              const CohesiveBeams* beams) {
    const Index n = s.size();
    const int threads = omp_get_max_threads();
    if (shares_.threads() != threads) shares_ = core::ThreadShares(threads);
    if (pairs_ && x_at_build_.size() != s.x.size()) renew_list(s, beams); // the first list
    worst_.assign(static_cast<size_t>(threads), 0.0);
    check_time_.assign(static_cast<size_t>(threads), 0.0);
    // The cost of an element: its list row and the plane.
    const auto cost = [&](Index i) {
        return pairs_ ? static_cast<double>(list_.offset[i] + i) : static_cast<double>(i);
    };
    // One parallel region: each thread checks how far its own elements moved since
    // the list was built, and, once all have (one barrier), computes their forces
    // unless some element moved past half the skin. Then, rarely, the list is rebuilt
    // outside and the forces computed in a second region. (Two regions every call
    // cost a tenth of this kernel on two threads.)
    const auto first = [&](int t) { return core::split_at(n, shares_.before(t), cost); };
    bool stale = false;
    const auto pass = [&](bool check) {
#pragma omp parallel num_threads(threads)
        {
            const int nt = omp_get_num_threads(), me = omp_get_thread_num();
            if (check) {
                for (int t = me; t < threads; t += nt) {
                    const double start = omp_get_wtime();
                    const Index last = first(t + 1);
                    double worst = 0.0;
                    for (Index i = first(t); i < last; ++i)
                        worst = std::max(worst, (s.x[i] - x_at_build_[i]).squaredNorm());
                    worst_[static_cast<size_t>(t)] = worst;
                    check_time_[static_cast<size_t>(t)] = omp_get_wtime() - start;
                }
#pragma omp barrier
            }
            if (check && past_half_skin(*std::max_element(worst_.begin(), worst_.end()))) {
                if (me == 0) stale = true;
            } else {
                for (int t = me; t < threads; t += nt) {
                    const double start = omp_get_wtime();
                    const Index last = first(t + 1);
                    for (Index i = first(t); i < last; ++i)
                        s.f[i] += force_on(s, i, third, beams);
                    shares_.record(t,
                                   check_time_[static_cast<size_t>(t)] + omp_get_wtime() - start);
                }
            }
        }
    };
    pass(pairs_);
    if (stale) {
        renew_list(s, beams);
        std::fill(worst_.begin(), worst_.end(), 0.0);
        std::fill(check_time_.begin(), check_time_.end(), 0.0);
        pass(false);
    }
    shares_.update();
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
    const double k = laws_.normal.stiffness;
    double e = 0.0;
    if (laws_.plane)
        for (const Workpiece& w : laws_.plane->planes)
            for (Index i = 0; i < s.size(); ++i) {
                const double overlap = -w.gap(s.x[i], radius_[i]);
                if (overlap > 0 && !removed(s.fixed[i])) e += 0.5 * k * overlap * overlap;
            }
    for (const Touch& t : touching_pairs(s, beams))
        e += 0.5 * k * t.overlap * t.overlap;
    return e;
}

std::vector<WearContacts::Touch> WearContacts::touching_pairs(const ElementState& s,
                                                              const CohesiveBeams* beams) const {
    std::vector<Touch> out;
    if (!pairs_ || list_.offset.empty()) return out;
    const Index n = s.size();
    for (Index i = 0; i < n; ++i)
        for (Index p = list_.offset[i]; p < list_.offset[i + 1]; ++p) {
            const Index j = list_.index[p];
            if (j < i) continue;
            const double reach = contact_reach(i, j, p, beams);
            if (reach < 0 || removed(s.fixed[i]) || removed(s.fixed[j])) continue;
            const double overlap = reach - (s.x[j] - s.x[i]).norm();
            if (overlap > 0)
                out.push_back({i, j, overlap, radius_[i] * radius_[j] / (radius_[i] + radius_[j])});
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
