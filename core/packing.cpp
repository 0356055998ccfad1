#include "core/packing.hpp"

#include "core/neighbour_grid.hpp"
#include "core/rng.hpp"
#include "core/stop_signal.hpp"
#include "core/thread_pilot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <omp.h>
#include <optional>
#include <stdexcept>

namespace abrade::core {

double mean_radius_for_count(const Shape& shape, Index n, double dispersion, double fraction) {
    // E[(1 + d u)^3] = 1 + d^2 for u uniform in [-1, 1].
    const double mean_cube = 1.0 + dispersion * dispersion;
    return std::cbrt(fraction * shape.volume() / (4.0 / 3.0 * kPi * n * mean_cube));
}

Index count_for_mean_radius(const Shape& shape, double radius, double dispersion, double fraction) {
    const double mean_cube = 1.0 + dispersion * dispersion;
    const double v = 4.0 / 3.0 * kPi * radius * radius * radius * mean_cube;
    return static_cast<Index>(std::llround(fraction * shape.volume() / v));
}

Index element_count(const PackingParams& p) {
    return p.target_count > 0
               ? p.target_count
               : count_for_mean_radius(p.shape, p.radius_mean, p.dispersion, p.packing_fraction);
}

namespace {

// Lens volume of two spheres of radii a, b at centre distance d < a + b.
double lens_volume(double a, double b, double d) {
    const double h = a + b - d;
    if (h <= 0) return 0.0;
    if (d <= std::abs(a - b)) return 4.0 / 3.0 * kPi * std::pow(std::min(a, b), 3);
    return kPi * h * h * (d * d + 2 * d * (a + b) - 3 * (a - b) * (a - b)) / (12 * d);
}

// Interleaves the bits of three 21-bit cell coordinates (z-order curve).
std::uint64_t morton(const Eigen::Vector3i& c) {
    auto spread = [](std::uint64_t v) {
        v &= 0x1fffff;
        v = (v | v << 32) & 0x1f00000000ffffULL;
        v = (v | v << 16) & 0x1f0000ff0000ffULL;
        v = (v | v << 8) & 0x100f00f00f00f00fULL;
        v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
        v = (v | v << 2) & 0x1249249249249249ULL;
        return v;
    };
    return spread(c.x()) | spread(c.y()) << 1 | spread(c.z()) << 2;
}

// FIRE minimisation of the overlap energy, in units where R_mean = 1 and k = 1.
struct Relaxer {
    Relaxer(const Shape& s, std::vector<Vec3>& positions, const std::vector<double>& radii)
        : shape(s), x(positions), r(radii) {}
    const Shape& shape; // scaled to units of R_mean
    std::vector<Vec3>& x;
    const std::vector<double>& r;
    std::vector<Vec3> v, f;
    NeighbourList list;
    std::vector<Vec3> x_at_build;
    double skin = 0.3;

    void rebuild() {
        list = build_neighbour_list(x, r, skin);
        x_at_build = x;
    }
    void maybe_rebuild() {
        double worst = 0.0;
        const auto n = static_cast<Index>(x.size());
#pragma omp parallel for schedule(static) reduction(max : worst)
        for (Index i = 0; i < n; ++i)
            worst = std::max(worst, (x[i] - x_at_build[i]).squaredNorm());
        if (4.0 * worst > skin * skin) rebuild();
    }
    // Each pair once, added to both ends: the rows are taken in increasing order, so
    // every element receives its terms in the order of its own sorted row, the sums of
    // a gather over the rows bit for bit (the term seen from the upper end is the
    // lower end's negated: the same difference, distance and overlap). Each thread
    // takes a range of rows; a pair whose upper end lies in a later thread's range is
    // evaluated by its lower end's thread before the barrier and added first by the
    // upper end's (its terms come from lower rows than any of that range's own).
    struct Cross {
        Index i, j;
        Vec3 term;
    };
    std::vector<std::vector<Cross>> cross;
    // The pair's term on i (overlap / d times x_i - x_j), false when apart.
    [[gnu::always_inline]] bool term(Index i, Index j, Vec3& out) const {
        const Vec3 dx = x[i] - x[j];
        // The square root only for a pair within a hair of touching (what decides is
        // the overlap, computed as a gather did).
        const double reach = r[i] + r[j], d2 = dx.squaredNorm();
        if (d2 > reach * reach * (1.0 + 1e-9)) return false;
        const double d = std::sqrt(d2);
        const double overlap = reach - d;
        if (!(overlap > 0 && d > 0)) return false;
        out = overlap / d * dx;
        return true;
    }
    double forces() {
        const auto n = static_cast<Index>(x.size());
        double f_max = 0.0;
        cross.resize(static_cast<size_t>(omp_get_max_threads()));
#pragma omp parallel reduction(max : f_max)
        {
            const int t = omp_get_thread_num(), nt = omp_get_num_threads();
            const Index a = n * t / nt, b = n * (t + 1) / nt;
            std::vector<Cross>& mine = cross[static_cast<size_t>(t)];
            mine.clear();
            Vec3 tij;
            for (Index i = a; i < b; ++i) {
                const auto row = list.row(i);
                for (auto it = std::lower_bound(row.begin(), row.end(), b); it != row.end(); ++it)
                    if (term(i, *it, tij)) mine.push_back({i, *it, tij});
            }
            for (Index i = a; i < b; ++i)
                f[i].setZero();
#pragma omp barrier
            for (int u = 0; u < t; ++u)
                for (const Cross& c : cross[static_cast<size_t>(u)])
                    if (c.j >= a && c.j < b) f[c.j] -= c.term;
            size_t next = 0; // this thread's cross pairs, in row order
            for (Index i = a; i < b; ++i) {
                Vec3 fi = f[i];
                const auto row = list.row(i);
                const auto end = std::lower_bound(row.begin(), row.end(), b);
                for (auto it = std::upper_bound(row.begin(), end, i); it != end; ++it)
                    if (term(i, *it, tij)) {
                        fi += tij;
                        f[*it] -= tij;
                    }
                for (; next < mine.size() && mine[next].i == i; ++next)
                    fi += mine[next].term;
                fi += shape.wall_push(x[i], r[i]);
                f[i] = fi;
                f_max = std::max(f_max, fi.norm());
            }
        }
        return f_max;
    }
    int run(int max_iterations, double tolerance, bool follow_threads, const ProgressFn& progress,
            double& residual) {
        // Another program holding a core makes two threads lose to one at every
        // barrier (three regions an iteration): the count follows the free cores, as
        // a run's does; any count packs the same bits.
        std::optional<ThreadPilot> pilot;
        if (follow_threads && omp_get_max_threads() > 1) {
            ThreadPilot::Settings ps;
            ps.most = omp_get_max_threads();
            pilot.emplace(ps);
        }
        const size_t n = x.size();
        v.assign(n, Vec3::Zero());
        f.assign(n, Vec3::Zero());
        rebuild();
        const double dt_max = 0.2, max_step = 0.1;
        double dt = 0.05, alpha = 0.1;
        int n_positive = 0, it = 0;
        residual = forces();
        for (; it < max_iterations && residual > tolerance; ++it) {
            // A large body packs for minutes: SIGINT / SIGTERM (when `abrade run`
            // installed their handlers) must not wait for the run's loop.
            if (const int sig = stop_requested()) throw StoppedBeforeRun(sig, "packing");
            double power = 0.0, vv = 0.0, ff = 0.0;
            for (size_t i = 0; i < n; ++i) {
                power += f[i].dot(v[i]);
                vv += v[i].squaredNorm();
                ff += f[i].squaredNorm();
            }
            if (power > 0) {
                if (++n_positive > 5) {
                    dt = std::min(1.1 * dt, dt_max);
                    alpha *= 0.99;
                }
            } else {
                n_positive = 0;
                dt *= 0.5;
                alpha = 0.1;
                for (Vec3& vi : v)
                    vi.setZero();
                vv = 0.0;
            }
            const double mix = ff > 0 ? alpha * std::sqrt(vv / ff) : 0.0;
            // Each element on its own (the sums above stay in one order).
#pragma omp parallel for schedule(static)
            for (size_t i = 0; i < n; ++i) {
                v[i] = (1 - alpha) * v[i] + mix * f[i] + dt * f[i];
                Vec3 step = dt * v[i];
                const double len = step.norm();
                if (len > max_step) step *= max_step / len; // no jumps through neighbours
                x[i] += step;
            }
            maybe_rebuild();
            residual = forces();
            if (pilot) pilot->tick();
            if (progress && it % 500 == 0)
                progress(std::min(1.0, static_cast<double>(it) / max_iterations), "relaxing");
        }
        return it;
    }
};

} // namespace

Body pack(const PackingParams& p, const ProgressFn& progress) {
    const auto t0 = std::chrono::steady_clock::now();
    if (p.dispersion < 0 || p.dispersion >= 1)
        throw std::invalid_argument("dispersion must be in [0, 1)");
    const double r_mean =
        p.target_count > 0
            ? mean_radius_for_count(p.shape, p.target_count, p.dispersion, p.packing_fraction)
            : p.radius_mean;
    const Index n = element_count(p);
    if (n < 1) throw std::invalid_argument("the body holds no element at this radius");

    Rng rng(p.seed);
    std::vector<double> r(static_cast<size_t>(n));
    for (double& ri : r)
        ri = 1.0 + p.dispersion * rng.uniform(-1.0, 1.0);
    if (p.target_count > 0) {
        // Scale the drawn radii so the nominal fraction is met exactly.
        double sum_cube = 0.0;
        for (const double ri : r)
            sum_cube += ri * ri * ri;
        const double want =
            p.packing_fraction * p.shape.volume() / (4.0 / 3.0 * kPi) / (r_mean * r_mean * r_mean);
        const double s = std::cbrt(want / sum_cube);
        for (double& ri : r)
            ri *= s;
    }

    // Work in units of the mean radius.
    Shape unit = p.shape;
    unit.radius /= r_mean;
    unit.height /= r_mean;
    unit.size /= r_mean;
    const Vec3 lo = unit.bbox_min(), hi = unit.bbox_max();
    std::vector<Vec3> x(static_cast<size_t>(n));
    for (Index i = 0; i < n; ++i) {
        Vec3 c;
        int tries = 0;
        do {
            c = Vec3(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                     rng.uniform(lo.z(), hi.z()));
        } while (unit.signed_distance(c) > -r[i] && ++tries < 10000);
        x[i] = c;
    }

    Relaxer relax(unit, x, r);
    double residual = 0.0;
    const int iterations =
        relax.run(p.max_iterations, p.force_tolerance, p.follow_threads, progress, residual);

    // Spatial order: sort by z-order of 2-radius cells, so neighbours sit close in memory.
    NeighbourGrid grid;
    grid.build(x, 2.0);
    std::vector<std::uint64_t> key(static_cast<size_t>(n));
    for (Index i = 0; i < n; ++i)
        key[i] = morton(grid.cell_coords(x[i]));
    std::vector<Index> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return key[a] < key[b]; });

    Body body;
    body.shape = p.shape;
    body.elements.radius.resize(static_cast<size_t>(n));
    body.elements.position.resize(static_cast<size_t>(n));
    for (Index k = 0; k < n; ++k) {
        body.elements.radius[k] = r[order[k]] * r_mean;
        body.elements.position[k] = x[order[k]] * r_mean;
    }
    bond_touching_pairs(body, p.bond_gap);
    body.report.iterations = iterations;
    body.report.residual_force = residual;
    body.report.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    body.fingerprint = fingerprint(p);
    return body;
}

void bond_touching_pairs(Body& body, double bond_gap) {
    const auto& pos = body.elements.position;
    const auto& rad = body.elements.radius;
    const Index n = body.elements.size();
    double r_max = 0.0;
    for (Index i = 0; i < n; ++i)
        r_max = std::max(r_max, rad[i]);
    const NeighbourList list = build_neighbour_list(pos, rad, bond_gap * r_max);
    BeamStore beams;
    for (Index i = 0; i < n; ++i) {
        for (const Index j : list.row(i)) {
            if (j <= i) continue;
            const double d = (pos[i] - pos[j]).norm();
            const double gap = d - rad[i] - rad[j];
            if (gap < bond_gap * 0.5 * (rad[i] + rad[j])) {
                beams.i.push_back(i);
                beams.j.push_back(j);
                beams.length0.push_back(d);
            }
        }
    }
    body.beams = std::move(beams);
    measure_packing(body);
}

FloaterBonds bond_floaters(Body& body, int min_beams) {
    if (min_beams <= 0) return {};
    const auto& pos = body.elements.position;
    const auto& rad = body.elements.radius;
    const Index n = body.elements.size();
    BeamStore& beams = body.beams;
    std::vector<int> count(static_cast<size_t>(n), 0);
    std::vector<std::vector<Index>> joined(static_cast<size_t>(n));
    for (Index k = 0; k < beams.size(); ++k) {
        ++count[beams.i[k]];
        ++count[beams.j[k]];
        joined[beams.i[k]].push_back(beams.j[k]);
        joined[beams.j[k]].push_back(beams.i[k]);
    }
    const auto short_of = [&] {
        return static_cast<Index>(
            std::count_if(count.begin(), count.end(), [&](int c) { return c < min_beams; }));
    };
    if (short_of() == 0) return {};
    double r_max = 0.0;
    for (Index i = 0; i < n; ++i)
        r_max = std::max(r_max, rad[i]);
    const NeighbourList list = build_neighbour_list(pos, rad, r_max);
    const Index before = beams.size();
    for (Index i = 0; i < n; ++i) {
        if (count[i] >= min_beams) continue;
        std::vector<std::pair<double, Index>> near;
        for (const Index j : list.row(i)) {
            if (j == i) continue;
            const auto& ji = joined[i];
            if (std::find(ji.begin(), ji.end(), j) != ji.end()) continue;
            const double gap = (pos[i] - pos[j]).norm() - rad[i] - rad[j];
            if (gap < r_max) near.emplace_back(gap, j);
        }
        std::sort(near.begin(), near.end());
        for (const auto& [gap, j] : near) {
            if (count[i] >= min_beams) break;
            beams.i.push_back(std::min(i, j));
            beams.j.push_back(std::max(i, j));
            beams.length0.push_back((pos[i] - pos[j]).norm());
            ++count[i];
            ++count[j];
            joined[i].push_back(j);
            joined[j].push_back(i);
        }
    }
    // Sorted by (i, j), as bond_touching_pairs leaves them.
    std::vector<Index> order(static_cast<size_t>(beams.size()));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](Index a, Index b) {
        return std::pair(beams.i[a], beams.j[a]) < std::pair(beams.i[b], beams.j[b]);
    });
    BeamStore sorted;
    for (const Index k : order) {
        sorted.i.push_back(beams.i[k]);
        sorted.j.push_back(beams.j[k]);
        sorted.length0.push_back(beams.length0[k]);
    }
    const FloaterBonds result{sorted.size() - before, short_of()};
    beams = std::move(sorted);
    measure_packing(body);
    return result;
}

void measure_packing(Body& body) {
    const auto& pos = body.elements.position;
    const auto& rad = body.elements.radius;
    const Index n = body.elements.size();
    double sum_r = 0.0, sum_v = 0.0, lens = 0.0, max_overlap = 0.0, sum_overlap = 0.0;
    for (Index i = 0; i < n; ++i) {
        sum_r += rad[i];
        sum_v += body.elements.volume(i);
    }
    for (Index k = 0; k < body.beams.size(); ++k) {
        const Index i = body.beams.i[k], j = body.beams.j[k];
        const double d = (pos[i] - pos[j]).norm();
        const double overlap = std::max(0.0, rad[i] + rad[j] - d) / std::min(rad[i], rad[j]);
        max_overlap = std::max(max_overlap, overlap);
        sum_overlap += overlap;
        lens += lens_volume(rad[i], rad[j], d);
    }
    PackingReport& rep = body.report;
    rep.n_elements = n;
    rep.n_beams = body.beams.size();
    rep.mean_radius = n > 0 ? sum_r / n : 0.0;
    rep.packing_fraction = sum_v / body.shape.volume();
    rep.packing_fraction_net = (sum_v - lens) / body.shape.volume();
    rep.mean_coordination = n > 0 ? 2.0 * rep.n_beams / n : 0.0;
    rep.max_overlap = max_overlap;
    rep.mean_overlap = rep.n_beams > 0 ? sum_overlap / rep.n_beams : 0.0;
}

std::uint64_t fingerprint(const PackingParams& p) {
    // FNV-1a over the parameters that decide the body.
    std::uint64_t h = 1469598103934665603ULL;
    auto mix = [&h](const void* data, size_t len) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (size_t k = 0; k < len; ++k)
            h = (h ^ b[k]) * 1099511628211ULL;
    };
    const int kind = static_cast<int>(p.shape.kind);
    mix(&kind, sizeof kind);
    for (const double v :
         {p.shape.radius, p.shape.height, p.shape.size.x(), p.shape.size.y(), p.shape.size.z(),
          p.radius_mean, p.dispersion, p.packing_fraction, p.bond_gap, p.force_tolerance})
        mix(&v, sizeof v);
    mix(&p.target_count, sizeof p.target_count);
    mix(&p.seed, sizeof p.seed);
    mix(&p.max_iterations, sizeof p.max_iterations);
    return h;
}

} // namespace abrade::core
