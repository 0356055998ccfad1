#include "core/shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace abrade::core {

namespace {
struct Term {
    double d = 0.0;
    Vec3 n = Vec3::Zero();
};
Term sphere_term(const Vec3& p, const Vec3& c, double r) {
    const Vec3 v = p - c;
    const double len = v.norm();
    return {len - r, len > 0 ? Vec3(v / len) : Vec3(0, 0, -1)};
}
// At most six boundary parts (a box); a fixed array keeps the hot loop free of allocation.
struct Parts {
    std::array<Term, 6> t;
    int n = 0;
    Parts(std::initializer_list<Term> list) {
        for (const Term& x : list)
            t[static_cast<size_t>(n++)] = x;
    }
    const Term* begin() const { return t.data(); }
    const Term* end() const { return t.data() + n; }
};

// The boundary parts of a shape, each as (signed distance, outward normal) at p.
Parts parts(const Shape& s, const Vec3& p) {
    switch (s.kind) {
    case ShapeKind::Sphere:
        return {sphere_term(p, Vec3(0, 0, s.radius), s.radius)};
    case ShapeKind::HalfSphere:
        return {sphere_term(p, Vec3(0, 0, s.radius), s.radius), {p.z() - s.radius, Vec3(0, 0, 1)}};
    case ShapeKind::Cap:
        return {sphere_term(p, Vec3(0, 0, s.radius), s.radius), {p.z() - s.height, Vec3(0, 0, 1)}};
    case ShapeKind::Box: {
        const Vec3 h = 0.5 * s.size;
        return {{p.x() - h.x(), Vec3(1, 0, 0)},      {-h.x() - p.x(), Vec3(-1, 0, 0)},
                {p.y() - h.y(), Vec3(0, 1, 0)},      {-h.y() - p.y(), Vec3(0, -1, 0)},
                {p.z() - s.size.z(), Vec3(0, 0, 1)}, {-p.z(), Vec3(0, 0, -1)}};
    }
    case ShapeKind::Cylinder: {
        const double rho = std::hypot(p.x(), p.y());
        const Vec3 nr = rho > 0 ? Vec3(p.x() / rho, p.y() / rho, 0) : Vec3(1, 0, 0);
        return {{rho - s.radius, nr}, {p.z() - s.height, Vec3(0, 0, 1)}, {-p.z(), Vec3(0, 0, -1)}};
    }
    case ShapeKind::Disk: {
        // Axis along y through (0, 0, R): the disk stands on its rim.
        const Vec3 v(p.x(), 0, p.z() - s.radius);
        const double rho = v.norm();
        const Vec3 nr = rho > 0 ? Vec3(v / rho) : Vec3(0, 0, -1);
        const double h = 0.5 * s.height;
        return {{rho - s.radius, nr}, {p.y() - h, Vec3(0, 1, 0)}, {-h - p.y(), Vec3(0, -1, 0)}};
    }
    }
    throw std::logic_error("unknown shape");
}
Term binding(const Shape& s, const Vec3& p) {
    const Parts t = parts(s, p);
    return *std::max_element(t.begin(), t.end(),
                             [](const Term& a, const Term& b) { return a.d < b.d; });
}
} // namespace

double Shape::signed_distance(const Vec3& p) const {
    return binding(*this, p).d;
}
Vec3 Shape::outward_normal(const Vec3& p) const {
    return binding(*this, p).n;
}

std::vector<double> Shape::part_distances(const Vec3& p) const {
    std::vector<double> out;
    for (const Term& t : parts(*this, p))
        out.push_back(t.d);
    return out;
}

std::vector<std::string> Shape::part_names() const {
    switch (kind) {
    case ShapeKind::Sphere:
        return {"sphere"};
    case ShapeKind::HalfSphere:
    case ShapeKind::Cap:
        return {"sphere", "top"};
    case ShapeKind::Box:
        return {"x+", "x-", "y+", "y-", "top", "bottom"};
    case ShapeKind::Cylinder:
        return {"side", "top", "bottom"};
    case ShapeKind::Disk:
        return {"rim", "face+", "face-"};
    }
    return {};
}

std::vector<double> Shape::part_areas() const {
    const double r = radius;
    switch (kind) {
    case ShapeKind::Sphere:
        return {4 * kPi * r * r};
    case ShapeKind::HalfSphere:
        return {2 * kPi * r * r, kPi * r * r};
    case ShapeKind::Cap:
        return {2 * kPi * r * height, kPi * top_radius() * top_radius()};
    case ShapeKind::Box:
        return {size.y() * size.z(), size.y() * size.z(), size.x() * size.z(),
                size.x() * size.z(), size.x() * size.y(), size.x() * size.y()};
    case ShapeKind::Cylinder:
        return {2 * kPi * r * height, kPi * r * r, kPi * r * r};
    case ShapeKind::Disk:
        return {2 * kPi * r * height, kPi * r * r, kPi * r * r};
    }
    return {};
}

Vec3 Shape::wall_push(const Vec3& p, double r) const {
    Vec3 f = Vec3::Zero();
    for (const Term& t : parts(*this, p))
        if (t.d + r > 0) f -= (t.d + r) * t.n;
    return f;
}

double Shape::volume() const {
    switch (kind) {
    case ShapeKind::Sphere:
        return 4.0 / 3.0 * kPi * radius * radius * radius;
    case ShapeKind::HalfSphere:
        return 2.0 / 3.0 * kPi * radius * radius * radius;
    case ShapeKind::Cap:
        return kPi * height * height * (3.0 * radius - height) / 3.0;
    case ShapeKind::Box:
        return size.x() * size.y() * size.z();
    case ShapeKind::Cylinder:
    case ShapeKind::Disk:
        return kPi * radius * radius * height;
    }
    return 0.0;
}

Vec3 Shape::bbox_min() const {
    switch (kind) {
    case ShapeKind::Box:
        return Vec3(-0.5 * size.x(), -0.5 * size.y(), 0.0);
    case ShapeKind::Disk:
        return Vec3(-radius, -0.5 * height, 0.0);
    default:
        return Vec3(-radius, -radius, 0.0);
    }
}

Vec3 Shape::bbox_max() const {
    switch (kind) {
    case ShapeKind::Sphere:
        return Vec3(radius, radius, 2 * radius);
    case ShapeKind::HalfSphere:
        return Vec3(radius, radius, radius);
    case ShapeKind::Cap: {
        const double r = height < radius ? std::sqrt(height * (2 * radius - height)) : radius;
        return Vec3(r, r, height);
    }
    case ShapeKind::Box:
        return Vec3(0.5 * size.x(), 0.5 * size.y(), size.z());
    case ShapeKind::Cylinder:
        return Vec3(radius, radius, height);
    case ShapeKind::Disk:
        return Vec3(radius, 0.5 * height, 2 * radius);
    }
    return Vec3::Zero();
}

double Shape::top_height() const {
    switch (kind) {
    case ShapeKind::Sphere:
    case ShapeKind::Disk:
        return kInf;
    case ShapeKind::HalfSphere:
        return radius;
    case ShapeKind::Cap:
    case ShapeKind::Cylinder:
        return height;
    case ShapeKind::Box:
        return size.z();
    }
    return kInf;
}

double Shape::top_radius() const {
    switch (kind) {
    case ShapeKind::Sphere:
    case ShapeKind::Disk:
        return 0.0;
    case ShapeKind::HalfSphere:
    case ShapeKind::Cylinder:
        return radius;
    case ShapeKind::Cap:
        return std::sqrt(std::max(0.0, height * (2 * radius - height)));
    case ShapeKind::Box:
        return std::sqrt(size.x() * size.y() / kPi); // radius of the disk of equal area
    }
    return 0.0;
}

const std::vector<std::string>& shape_kind_names() {
    static const std::vector<std::string> names{"box",  "cap",         "cylinder",
                                                "disk", "half_sphere", "sphere"};
    return names;
}

ShapeKind shape_kind_from_string(const std::string& name) {
    if (name == "sphere") return ShapeKind::Sphere;
    if (name == "half_sphere") return ShapeKind::HalfSphere;
    if (name == "cap") return ShapeKind::Cap;
    if (name == "box") return ShapeKind::Box;
    if (name == "cylinder") return ShapeKind::Cylinder;
    if (name == "disk") return ShapeKind::Disk;
    throw std::invalid_argument("unknown shape " + name);
}

std::string to_string(ShapeKind kind) {
    switch (kind) {
    case ShapeKind::Sphere:
        return "sphere";
    case ShapeKind::HalfSphere:
        return "half_sphere";
    case ShapeKind::Cap:
        return "cap";
    case ShapeKind::Box:
        return "box";
    case ShapeKind::Cylinder:
        return "cylinder";
    case ShapeKind::Disk:
        return "disk";
    }
    return "?";
}

} // namespace abrade::core
