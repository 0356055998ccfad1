#include "coupling/set_conditions.hpp"

#include "core/errors.hpp"
#include "coupling/scene.hpp"

#include <algorithm>
#include <iterator>

namespace abrade::coupling {

namespace {

std::string key(const std::string& name, const char* k) {
    return "condition." + name + "." + k;
}

} // namespace

void require(const core::CaseFile& c, const std::string& name, const char* k, const char* why) {
    if (!c.has(key(name, k)))
        throw InputError(c.file(), c.table_line("condition." + name),
                         "condition '" + name + "' needs " + key(name, k) + " (" + why + ")");
}

namespace {

const std::vector<Index>& members(const Scene& s, const std::string& name) {
    const std::string set = s.c.string(key(name, "set"));
    if (!s.body.sets.has(set)) s.c.fail(key(name, "set"), "this body has no set '" + set + "'");
    const auto& m = s.body.sets.get(set);
    if (m.empty()) s.c.fail(key(name, "set"), "set '" + set + "' is empty");
    return m;
}

Vec3 vec(const core::CaseFile& c, const std::string& k) {
    const auto v = c.reals(k);
    return Vec3(v[0], v[1], v[2]);
}

mechanics::Ramp ramp(const core::CaseFile& c, const std::string& name) {
    return {c.reals(key(name, "ramp_times")), c.reals(key(name, "ramp_factors"))};
}

// Each member's share: equal, or by area (R_i^2).
std::vector<double> shares(const Scene& s, const std::string& name, const std::vector<Index>& m) {
    std::vector<double> w(m.size(), 1.0 / static_cast<double>(m.size()));
    if (s.c.string(key(name, "share")) == "area") {
        double sum = 0.0;
        for (const Index i : m)
            sum += s.body.elements.radius[i] * s.body.elements.radius[i];
        for (size_t k = 0; k < m.size(); ++k)
            w[k] = s.body.elements.radius[m[k]] * s.body.elements.radius[m[k]] / sum;
    }
    return w;
}

// Per element: the set's area shared by the condition's rule.
std::vector<double> areas(const Scene& s, const std::string& name) {
    const auto& m = members(s, name);
    const auto w = shares(s, name, m);
    std::vector<double> a(static_cast<size_t>(s.body.elements.size()), 0.0);
    const double total = s.c.real(key(name, "area"));
    for (size_t k = 0; k < m.size(); ++k)
        a[m[k]] = total * w[k];
    return a;
}

} // namespace

void check_fix(const core::CaseFile& c, const std::string& name) {
    if (c.strings(key(name, "axes")).empty() && !c.boolean(key(name, "rotation")))
        throw InputError(c.file(), c.table_line("condition." + name),
                         "condition '" + name + "' (fix) holds nothing: give axes or rotation");
}

void check_ramped(const core::CaseFile& c, const std::string& name, const char* value) {
    require(c, name, value, "its value");
    if (c.reals(key(name, value)).size() != 3)
        c.fail(key(name, value), "expected three values [x, y, z]");
    const auto t = c.reals(key(name, "ramp_times")), f = c.reals(key(name, "ramp_factors"));
    if (t.size() != f.size())
        c.fail(key(name, t.size() > f.size() ? "ramp_times" : "ramp_factors"),
               "expected one ramp factor per ramp time");
    for (size_t k = 1; k < t.size(); ++k)
        if (!(t[k] > t[k - 1])) c.fail(key(name, "ramp_times"), "times must increase");
}

void check_velocity(const core::CaseFile& c, const std::string& name) {
    check_ramped(c, name, "velocity");
}
void check_force(const core::CaseFile& c, const std::string& name) {
    check_ramped(c, name, "force");
}
void check_held_temperature(const core::CaseFile& c, const std::string& name) {
    require(c, name, "temperature", "the value it is held at");
}
void check_heat_flux(const core::CaseFile& c, const std::string& name) {
    require(c, name, "flux", "the flux density");
    require(c, name, "area", "the surface the set stands for");
}
void check_set_convection(const core::CaseFile& c, const std::string& name) {
    require(c, name, "h", "the coefficient");
    require(c, name, "area", "the surface the set stands for");
}

unsigned char axis_bits(const Scene& s, const std::string& name) {
    unsigned char bits = 0;
    for (const auto& a : s.c.strings(key(name, "axes")))
        bits |= a == "x" ? mechanics::FixX : a == "y" ? mechanics::FixY : mechanics::FixZ;
    return bits;
}

void build_fix(Scene& s, const std::string& name) {
    const unsigned char bits =
        axis_bits(s, name) | (s.c.boolean(key(name, "rotation")) ? mechanics::FixRotation : 0);
    for (const Index i : members(s, name))
        s.mech->s.fixed[i] |= bits;
}

// Without axes, all three translations move as prescribed (the set is carried); with
// them, only those (a frictionless platen: the others stay free).
void build_velocity(Scene& s, const std::string& name) {
    const unsigned char bits = axis_bits(s, name);
    s.mech->velocities.push_back(
        {members(s, name), vec(s.c, key(name, "velocity")), ramp(s.c, name),
         bits != 0
             ? bits
             : static_cast<unsigned char>(mechanics::FixX | mechanics::FixY | mechanics::FixZ)});
}

void build_force(Scene& s, const std::string& name) {
    // Shared over the members with a beam: a rattler of the packing would fly off.
    std::vector<Index> m;
    const auto& bonded = s.body.sets.get("bonded");
    const auto& all = members(s, name);
    if (s.mech->beams)
        std::set_intersection(all.begin(), all.end(), bonded.begin(), bonded.end(),
                              std::back_inserter(m));
    else
        m = all;
    if (m.empty()) s.c.fail(key(name, "set"), "no element of the set has a beam");
    s.mech->set_forces.push_back(
        {m, shares(s, name, m), vec(s.c, key(name, "force")), ramp(s.c, name)});
}

void build_held_temperature(Scene& s, const std::string& name) {
    s.heat->hold(members(s, name), s.c.real(key(name, "temperature")) + kZeroCelsius);
}

void build_heat_flux(Scene& s, const std::string& name) {
    s.heat->add_source(thermal::ImposedFlux{s.c.real(key(name, "flux")), areas(s, name)});
}

void build_set_convection(Scene& s, const std::string& name) {
    s.heat->add_source(thermal::Convection{
        s.c.real(key(name, "h")), s.c.real(key(name, "ambient")) + kZeroCelsius, areas(s, name)});
}

} // namespace abrade::coupling
