#pragma once
// Body shapes. The workpiece plane is z = 0 and every shape rests on it, its lowest
// point at z = 0 and its flat top (if any) facing +z: the pressure surface.
#include "core/types.hpp"

#include <string>
#include <vector>

namespace abrade::core {

enum class ShapeKind { Sphere, HalfSphere, Cap, Box, Cylinder, Disk };

struct Shape {
    ShapeKind kind = ShapeKind::HalfSphere;
    double radius =
        150e-6;          ///< sphere, half sphere, cap: radius of the sphere; cylinder, disk: radius
    double height = 0.0; ///< cap: cut height; cylinder: length along z; disk: thickness along y
    Vec3 size = Vec3::Zero(); ///< box: edge lengths

    /// Signed distance to the boundary, negative inside. Exact for interior points
    /// up to the rims of the composite shapes, where it errs on the safe side.
    double signed_distance(const Vec3& p) const;
    /// Outward unit normal of the boundary part nearest to p (gradient of signed_distance).
    Vec3 outward_normal(const Vec3& p) const;
    /// Push of the walls on a sphere of radius r at p: the sum over every boundary
    /// part it overlaps of -(overlap) * normal. Summing (rather than taking the
    /// nearest part) keeps corner elements from flipping between walls.
    Vec3 wall_push(const Vec3& p, double r) const;
    double volume() const;
    Vec3 bbox_min() const;
    Vec3 bbox_max() const;
    /// Height of the flat top (pressure surface), or +inf for a sphere.
    double top_height() const;
    /// Radius of the flat top at z = top_height(); 0 for a sphere.
    double top_radius() const;

    /// The boundary is made of parts (a sphere surface, planes, a cylinder side), in a
    /// fixed order; these give each part's name and area.
    std::vector<std::string> part_names() const;
    std::vector<double> part_areas() const;
    /// Signed distance from p to each part's full surface, in part order.
    std::vector<double> part_distances(const Vec3& p) const;
};

ShapeKind shape_kind_from_string(const std::string& name);
const std::vector<std::string>& shape_kind_names();
std::string to_string(ShapeKind kind);

} // namespace abrade::core
