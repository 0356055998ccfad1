#pragma once
// Uniform cell grid over element centres, and the full (both-direction) neighbour
// list built from it. Rows are sorted, so a per-element gather over its row is in
// a fixed order: sums do not depend on the thread count.
#include "core/types.hpp"

#include <algorithm>
#include <span>
#include <vector>

namespace abrade::core {

class NeighbourGrid {
  public:
    /// Bins the points into cubic cells of edge cell_size (larger when the points
    /// spread so far that those cells would number more than 64 per point).
    void build(std::span<const Vec3> points, double cell_size);
    /// Calls f(j) for every point j in the 27 cells around p (including those far apart).
    template <class F> void for_each_near(const Vec3& p, F&& f) const;
    /// The same by slot: f(s) for the slots s of those points, where order()[s] is the
    /// point (slots run cell by cell, so data stored by slot is read in sequence).
    template <class F> void for_each_slot_near(const Vec3& p, F&& f) const;
    const std::vector<Index>& order() const { return order_; }
    /// Linear cell index of a point (for spatial sorting).
    long cell_of(const Vec3& p) const;
    Eigen::Vector3i cell_coords(const Vec3& p) const;

  private:
    Vec3 origin_ = Vec3::Zero();
    double inv_cell_ = 1.0;
    Eigen::Vector3i dims_ = Eigen::Vector3i::Ones();
    std::vector<Index> start_; ///< first slot of each cell in order_, size cells + 1
    std::vector<Index> order_; ///< point indices sorted by cell
};

/// Full neighbour list in compressed rows: pairs with centre distance below
/// r_i + r_j + skin. Row i lists j in increasing order.
struct NeighbourList {
    std::vector<Index> offset; ///< size n + 1
    std::vector<Index> index;
    std::span<const Index> row(Index i) const {
        return {index.data() + offset[i], static_cast<size_t>(offset[i + 1] - offset[i])};
    }
};

NeighbourList build_neighbour_list(std::span<const Vec3> positions, std::span<const double> radii,
                                   double skin);

template <class F> void NeighbourGrid::for_each_slot_near(const Vec3& p, F&& f) const {
    const Eigen::Vector3i c = cell_coords(p);
    // The three cells along x of each (y, z) row are consecutive: one run of slots.
    const int x0 = std::max(c.x() - 1, 0), x1 = std::min(c.x() + 1, dims_.x() - 1);
    for (int z = std::max(c.z() - 1, 0); z <= std::min(c.z() + 1, dims_.z() - 1); ++z)
        for (int y = std::max(c.y() - 1, 0); y <= std::min(c.y() + 1, dims_.y() - 1); ++y) {
            const long row = (static_cast<long>(z) * dims_.y() + y) * dims_.x();
            for (Index s = start_[row + x0]; s < start_[row + x1 + 1]; ++s)
                f(s);
        }
}

template <class F> void NeighbourGrid::for_each_near(const Vec3& p, F&& f) const {
    for_each_slot_near(p, [&](Index s) { f(order_[s]); });
}

} // namespace abrade::core
