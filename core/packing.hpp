#pragma once
// Dense random packing of polydisperse spheres inside a shape.
//
// Method (documented in the README): radii are drawn uniformly within
// +-dispersion of the mean; centres are placed uniformly at random inside the
// shape; then the overlap energy  E = sum 1/2 (r_i + r_j - d_ij)^2 + walls
// is minimised with FIRE (Bitzek et al. 2006), a quench from a random state as in
// O'Hern et al. (2003). The minimum is a jammed, isotropic packing whose residual
// overlaps are reported. Everything runs in a fixed order (gather per element),
// so the same parameters give the same body bit for bit on any thread count.
#include "core/body.hpp"

#include <cstdint>
#include <functional>

namespace abrade::core {

struct PackingParams {
    Shape shape;
    double radius_mean = 0.0; ///< m; used when target_count is 0
    Index target_count = 0;   ///< if > 0, the mean radius follows from it
    double dispersion = 0.25; ///< half width of the uniform radius spread, relative
    std::uint64_t seed = 1;
    double packing_fraction = 0.64; ///< nominal fraction the radii are drawn for
    double bond_gap = 0.02; ///< pairs closer than this gap (relative to mean pair radius) bond
    /// Floaters: elements with fewer beams are bonded to their nearest neighbours
    /// (bond_floaters) after packing or loading; not part of the fingerprint, since a
    /// body file keeps the body as packed.
    int min_beams = 0;
    int max_iterations = 30000;
    double force_tolerance = 1e-3; ///< relative to k R_mean; beams start stress-free, so this only
                                   ///< sets how settled the packing is
    /// The iterations' thread count follows the free cores (ThreadPilot, run.threads =
    /// "follow"); false: all of OMP_NUM_THREADS. Any count packs the same bits, so it
    /// is not part of the fingerprint.
    bool follow_threads = true;
};

/// The number of elements the packing makes: target_count, or what radius_mean gives.
Index element_count(const PackingParams& p);

using ProgressFn = std::function<void(double fraction_done, const std::string& what)>;

/// Mean radius that puts n elements of the given dispersion into the shape at the fraction.
double mean_radius_for_count(const Shape& shape, Index n, double dispersion, double fraction);
/// Element count for a mean radius.
Index count_for_mean_radius(const Shape& shape, double radius, double dispersion, double fraction);

Body pack(const PackingParams& params, const ProgressFn& progress = {});

/// Joins every pair closer than the bond gap; fills body.beams and the report's beam figures.
void bond_touching_pairs(Body& body, double bond_gap);

/// Floater elimination, as a bonded-particle genesis does (Potyondy and Cundall 2004):
/// every element with fewer than min_beams beams is joined to its nearest neighbours
/// (smallest gap first, ties by index; within one largest radius of gap) by beams of
/// rest length their distance, until it has min_beams. Elements are taken in index
/// order, and the beams stay sorted by (i, j). min_beams 0 leaves the body as it is.
struct FloaterBonds {
    Index added = 0; ///< beams added
    Index left = 0;  ///< elements still short of min_beams: nobody within reach
};
FloaterBonds bond_floaters(Body& body, int min_beams);

/// Fills the report's figures (fraction, coordination, overlaps) from elements and beams.
void measure_packing(Body& body);

std::uint64_t fingerprint(const PackingParams& params);

} // namespace abrade::core
