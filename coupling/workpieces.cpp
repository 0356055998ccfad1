#include "coupling/workpieces.hpp"

#include "core/errors.hpp"
#include "coupling/effect_registry.hpp"

#include <algorithm>
#include <cmath>

namespace abrade::coupling {

namespace {

std::string key(const std::string& name, const char* k) {
    return "plane." + name + "." + k;
}

// A unit vector from a key of three values (InputError when it has no length).
Vec3 direction(const core::CaseFile& c, const std::string& k) {
    const auto v = c.reals(k);
    if (v.size() != 3) c.fail(k, "expected three values [x, y, z]");
    const Vec3 d(v[0], v[1], v[2]);
    if (!(d.norm() > 0)) c.fail(k, "a direction needs a length");
    return d.normalized();
}

} // namespace

std::vector<mechanics::Workpiece> workpieces(const core::CaseFile& c) {
    std::vector<mechanics::Workpiece> out;
    const double mu = c.real("contact.friction");
    for (const std::string& name : c.names("plane")) {
        mechanics::Workpiece w;
        w.name = name;
        const auto p = c.reals(key(name, "point"));
        w.point = Vec3(p[0], p[1], p[2]);
        w.normal = direction(c, key(name, "normal"));
        w.sliding_direction = direction(c, key(name, "sliding_direction"));
        w.speed = c.real(key(name, "speed"));
        w.friction = c.real_if(key(name, "friction")).value_or(mu);
        out.push_back(w);
    }
    if (!out.empty()) return out;
    mechanics::Workpiece w;
    const std::vector<double> dir = c.reals("workpiece.sliding_direction");
    w.sliding_direction = Vec3(dir[0], dir[1], 0.0).normalized();
    w.speed = c.real("workpiece.speed");
    w.friction = mu;
    return {w};
}

void check_workpieces(const core::CaseFile& c, const std::vector<std::string>& effects) {
    const auto names = c.names("plane");
    if (names.empty()) {
        const std::vector<double> slide = c.reals("workpiece.sliding_direction");
        if (slide.size() != 3 || std::abs(slide[2]) > 0 ||
            slide[0] * slide[0] + slide[1] * slide[1] == 0)
            c.fail("workpiece.sliding_direction",
                   "expected [x, y, 0], a direction in the workpiece plane z = 0");
        return;
    }
    const std::string first = "plane." + names.front();
    if (!listed(effects, "plane_contact"))
        throw InputError(c.file(), c.table_line(first),
                         "[" + first +
                             "]: planes act through the effect plane_contact, which "
                             "the case does not list");
    for (const char* k : {"workpiece.speed", "workpiece.sliding_direction"})
        if (c.has(k)) c.fail(k, "the case's [plane.NAME] tables replace [workpiece]");
    for (const std::string& name : names) {
        if (c.reals(key(name, "point")).size() != 3)
            c.fail(key(name, "point"), "expected three values [x, y, z]");
        const Vec3 n = direction(c, key(name, "normal"));
        const Vec3 d = direction(c, key(name, "sliding_direction"));
        if (std::abs(n.dot(d)) > 1e-9)
            c.fail(key(name, "sliding_direction"),
                   "the sliding direction must lie in the plane (normal to " + key(name, "normal") +
                       ")");
    }
    if (names.size() > 1)
        for (const char* heat : {"contact_flux", "friction_heating"})
            if (listed(effects, heat))
                throw InputError(c.file(), c.table_line("plane." + names[1]),
                                 std::string("effect ") + heat +
                                     " takes its heat from one workpiece: give one plane");
}

} // namespace abrade::coupling
