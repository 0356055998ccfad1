#pragma once
// How a grain's load is shared over the elements of its pressure surface (effect
// load, key load.share). "equal" is the paper's: every element the same force, a
// uniform pressure on the flat top. "boussinesq" is the normal traction a point
// force at the body's lowest point gives across a plane of a half-space,
// 3 F z^3 / (2 pi rho^5) (rho the distance from the point, z the depth), times each
// element's cross section R_i^2: what the rest of a larger grain passes across a
// cut close above its contact. A bottom zone cut 42 um above a settled contact and
// loaded uniformly sends its rim's load inward through a thin wedge and breaks
// under the cut; the whole half sphere's stress across the same plane follows
// Boussinesq's within 25 % (docs/validation.md, "The loaded cut's traction").
#include "core/types.hpp"

#include <vector>

namespace abrade::mechanics {

/// Each element's share of the load (summing to 1) by R_i^2 z_i^3 / rho_i^5, with
/// (x_i, y_i, z_i) its centre relative to the point force (z_i > 0 towards the cut)
/// and rho_i its distance from it.
std::vector<double> boussinesq_shares(const std::vector<Vec3>& centre,
                                      const std::vector<double>& radius, const Vec3& point);

} // namespace abrade::mechanics
