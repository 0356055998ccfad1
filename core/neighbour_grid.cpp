#include "core/neighbour_grid.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>
#include <string>

namespace abrade::core {

Eigen::Vector3i NeighbourGrid::cell_coords(const Vec3& p) const {
    Eigen::Vector3i c;
    for (int a = 0; a < 3; ++a) { // clamped before the cast: a far point stays defined
        const double v = std::floor((p[a] - origin_[a]) * inv_cell_);
        c[a] = static_cast<int>(std::clamp(v, 0.0, static_cast<double>(dims_[a] - 1)));
    }
    return c;
}

long NeighbourGrid::cell_of(const Vec3& p) const {
    const Eigen::Vector3i c = cell_coords(p);
    return (static_cast<long>(c.z()) * dims_.y() + c.y()) * dims_.x() + c.x();
}

void NeighbourGrid::build(std::span<const Vec3> points, double cell_size) {
    Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec3& p = points[i];
        if (!p.allFinite())
            throw NumericalError("neighbour grid: non-finite position (" + std::to_string(p.x()) +
                                 ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) +
                                 ") of element " + std::to_string(i));
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    if (points.empty()) lo = hi = Vec3::Zero();
    origin_ = lo;
    // Points spread far apart (an element flung off before the energy watch stops the
    // run) would ask for more cells than memory holds: past a generous bound the cells
    // grow, which only makes the 27 cells around a point hold more candidates. A
    // packed body needs about one cell per element.
    const double most = 64.0 * static_cast<double>(points.size()) + 4096.0;
    const Vec3 span = hi - lo;
    double edge = cell_size;
    auto cells = [&](double e) {
        return (std::floor(span.x() / e) + 1) * (std::floor(span.y() / e) + 1) *
               (std::floor(span.z() / e) + 1);
    };
    while (cells(edge) > most)
        edge *= 1.25 * std::cbrt(cells(edge) / most);
    inv_cell_ = 1.0 / edge;
    for (int a = 0; a < 3; ++a)
        dims_[a] = std::max(1, static_cast<int>(std::floor(span[a] * inv_cell_)) + 1);
    const long n_cells = static_cast<long>(dims_.x()) * dims_.y() * dims_.z();
    start_.assign(static_cast<size_t>(n_cells) + 1, 0);
    std::vector<long> cell(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        cell[i] = cell_of(points[i]);
        ++start_[static_cast<size_t>(cell[i]) + 1];
    }
    for (long c = 0; c < n_cells; ++c)
        start_[c + 1] += start_[c];
    order_.resize(points.size());
    std::vector<Index> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < points.size(); ++i)
        order_[fill[cell[i]]++] = static_cast<Index>(i);
}

NeighbourList build_neighbour_list(std::span<const Vec3> positions, std::span<const double> radii,
                                   double skin) {
    const auto n = static_cast<Index>(positions.size());
    double r_max = 0.0;
    for (const double r : radii)
        r_max = std::max(r_max, r);
    NeighbourGrid grid;
    grid.build(positions, 2.0 * r_max + skin);
    // The candidates' positions and radii by slot, so each cell's are read in sequence.
    const std::vector<Index>& order = grid.order();
    std::vector<Vec3> at(static_cast<size_t>(n));
    std::vector<double> radius(static_cast<size_t>(n));
    for (Index s = 0; s < n; ++s) {
        at[s] = positions[order[s]];
        radius[s] = radii[order[s]];
    }

    // One pass: each thread lists its own rows (a contiguous range) into its buffer,
    // sorted; the rows are then laid end to end. Every row holds the same entries in
    // the same order on any thread count.
    NeighbourList list;
    list.offset.assign(static_cast<size_t>(n) + 1, 0);
    std::vector<std::vector<Index>> part(static_cast<size_t>(omp_get_max_threads()));
    std::vector<Index> first(part.size() + 1, n);
#pragma omp parallel
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
        const Index a = n * t / nt, b = n * (t + 1) / nt;
        first[static_cast<size_t>(t)] = a;
        std::vector<Index>& mine = part[static_cast<size_t>(t)];
        mine.clear();
        for (Index i = a; i < b; ++i) {
            const Vec3 p = positions[i];
            const double ri = radii[i];
            const size_t begin = mine.size();
            grid.for_each_slot_near(p, [&](Index s) {
                const double cut = ri + radius[s] + skin;
                if ((p - at[s]).squaredNorm() < cut * cut && order[s] != i)
                    mine.push_back(order[s]);
            });
            std::sort(mine.begin() + static_cast<std::ptrdiff_t>(begin), mine.end());
            list.offset[i + 1] = static_cast<Index>(mine.size() - begin);
        }
    }
    for (Index i = 0; i < n; ++i)
        list.offset[i + 1] += list.offset[i];
    list.index.resize(static_cast<size_t>(list.offset[n]));
    for (size_t t = 0; t < part.size(); ++t)
        if (!part[t].empty())
            std::copy(part[t].begin(), part[t].end(), list.index.begin() + list.offset[first[t]]);
    return list;
}

} // namespace abrade::core
