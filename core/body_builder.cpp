#include "core/body_builder.hpp"

#include "core/case_sets.hpp"

#include <cmath>
#include <sstream>

namespace abrade::core {

PackingParams packing_params(const CaseFile& c) {
    PackingParams p;
    Shape& s = p.shape;
    s.kind = shape_kind_from_string(c.string("body.shape"));
    const double diameter = c.real("body.diameter");
    s.radius = 0.5 * diameter;
    auto forbid = [&](const char* key, const char* why) {
        if (c.has(key))
            c.fail(key,
                   std::string("not used by shape '") + c.string("body.shape") + "' (" + why + ")");
    };
    switch (s.kind) {
    case ShapeKind::Cap: {
        const bool h = c.has("body.cap_height"), t = c.has("body.top_radius");
        if (h == t)
            c.fail(h ? "body.cap_height" : "body.shape",
                   "a cap needs exactly one of body.cap_height and body.top_radius");
        if (h) {
            s.height = c.real("body.cap_height");
            if (s.height > s.radius)
                c.fail("body.cap_height", "a cap is cut below the sphere's equator: expected <= " +
                                              std::to_string(s.radius) + " m");
        } else {
            const double rt = c.real("body.top_radius");
            if (rt >= s.radius)
                c.fail("body.top_radius",
                       "expected less than the sphere radius " + std::to_string(s.radius) + " m");
            s.height = s.radius - std::sqrt(s.radius * s.radius - rt * rt);
        }
        break;
    }
    case ShapeKind::Box: {
        const auto size = c.reals("body.size");
        if (size.size() != 3) c.fail("body.size", "expected three edge lengths [x, y, z]");
        s.size = Vec3(size[0], size[1], size[2]);
        forbid("body.cap_height", "caps only");
        break;
    }
    case ShapeKind::Cylinder:
    case ShapeKind::Disk:
        s.height = c.real("body.length");
        forbid("body.cap_height", "caps only");
        forbid("body.top_radius", "caps only");
        break;
    default:
        forbid("body.cap_height", "caps only");
        forbid("body.top_radius", "caps only");
        break;
    }
    const bool has_r = c.has("body.element_radius"), has_n = c.has("body.element_count");
    if (has_r == has_n)
        c.fail(has_r ? "body.element_count" : "body.shape",
               "give exactly one of body.element_radius and body.element_count");
    p.dispersion = c.real("body.dispersion");
    p.packing_fraction = c.real("body.packing_fraction");
    p.seed = static_cast<std::uint64_t>(c.integer("body.seed"));
    p.bond_gap = c.real("body.bond_gap");
    p.min_beams = static_cast<int>(c.integer("body.min_beams"));
    p.max_iterations = static_cast<int>(c.integer("body.max_iterations"));
    p.follow_threads = c.string("run.threads") == "follow";
    if (has_r) {
        p.radius_mean = c.real("body.element_radius");
        const double r_max = p.radius_mean * (1 + p.dispersion);
        const Vec3 extent = s.bbox_max() - s.bbox_min();
        if (2 * r_max >= extent.minCoeff())
            c.fail("body.element_radius", "elements larger than the body: the body's smallest "
                                          "extent is " +
                                              std::to_string(extent.minCoeff()) + " m");
        const Index n = count_for_mean_radius(s, p.radius_mean, p.dispersion, p.packing_fraction);
        if (n < 2) c.fail("body.element_radius", "the body would hold fewer than two elements");
        if (n > 50000000)
            c.fail("body.element_radius",
                   "the body would hold " + std::to_string(n) + " elements, more than 5e7");
    } else {
        p.target_count = static_cast<Index>(c.integer("body.element_count"));
        const double r = mean_radius_for_count(s, p.target_count, p.dispersion, p.packing_fraction);
        const Vec3 extent = s.bbox_max() - s.bbox_min();
        if (2 * r * (1 + p.dispersion) >= extent.minCoeff())
            c.fail("body.element_count", "too few elements: they would be larger than the body");
    }
    return p;
}

void make_sets(const CaseFile& c, Body& body) {
    const ElementStore& e = body.elements;
    const double half_r = 0.5 * body.report.mean_radius;
    const double contact_depth = c.real_if("sets.contact_depth").value_or(half_r);
    std::vector<Index> contact, pressure, bottom, top;
    const double top_z = body.shape.top_height();
    const double pressure_depth = c.real_if("sets.pressure_depth").value_or(half_r);
    for (Index i = 0; i < e.size(); ++i) {
        const double z = e.position[i].z(), r = e.radius[i];
        if (z - r <= contact_depth) contact.push_back(i);
        if (std::isfinite(top_z) && z + r >= top_z - pressure_depth) pressure.push_back(i);
    }
    if (contact.empty())
        c.fail("sets.contact_depth", "the contact_layer set is empty: no element reaches this "
                                     "close to the workpiece plane");
    body.sets.set("contact_layer", contact);
    if (std::isfinite(top_z)) {
        if (pressure.empty()) c.fail("sets.pressure_depth", "the pressure_surface set is empty");
        body.sets.set("pressure_surface", pressure);
    }
    if (c.has("sets.zone_height")) {
        const double h = c.real("sets.zone_height");
        const double z_max = body.shape.bbox_max().z();
        if (h >= z_max) {
            std::ostringstream os;
            os << "zone plane at " << h << " m is at or above the body's top (" << z_max << " m)";
            c.fail("sets.zone_height", os.str());
        }
        for (Index i = 0; i < e.size(); ++i)
            (e.position[i].z() < h ? bottom : top).push_back(i);
        if (bottom.empty()) c.fail("sets.zone_height", "the bottom_zone set is empty");
        body.sets.set("bottom_zone", bottom);
        body.sets.set("top_zone", top);
    }
    body.sets.set("third_body", {});
    // Elements with at least one beam: a rattler of the packing carries no load.
    std::vector<unsigned char> has_beam(static_cast<size_t>(e.size()), 0);
    for (Index k = 0; k < body.beams.size(); ++k)
        has_beam[body.beams.i[k]] = has_beam[body.beams.j[k]] = 1;
    std::vector<Index> bonded;
    for (Index i = 0; i < e.size(); ++i)
        if (has_beam[i]) bonded.push_back(i);
    body.sets.set("bonded", bonded);
    make_case_sets(c, body);
}

} // namespace abrade::core
