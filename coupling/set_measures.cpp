#include "coupling/set_measures.hpp"

#include <algorithm>
#include <limits>

namespace abrade::coupling {

namespace {
const char* const kAxes[] = {"x", "y", "z"};
const char* unit_of(const std::string& q) {
    return q == "displacement" ? "m" : q == "velocity" ? "m/s" : q == "force" ? "N" : "K";
}
// Least-squares slope of y against x over the set (0 when x does not vary).
template <class X, class Y> double slope(const std::vector<Index>& set, X x, Y y) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const Index i : set) {
        const double xi = x(i), yi = y(i);
        n += 1;
        sx += xi;
        sy += yi;
        sxx += xi * xi;
        sxy += xi * yi;
    }
    const double den = n * sxx - sx * sx;
    return den != 0 ? (n * sxy - sx * sy) / den : 0.0;
}
bool thermal(const std::string& q) {
    return q == "temperature" || q == "temperature_gradient" || q == "heat_flow";
}
} // namespace

SetMeasures::SetMeasures(const core::CaseFile& c, const core::Body& body, bool has_mechanics,
                         bool has_heat) {
    for (const std::string& name : c.names("measure")) {
        const std::string k = "measure." + name + ".";
        if (!c.has(k + "set")) c.fail(k + "quantities", "measure '" + name + "' needs a set");
        const std::string set = c.string(k + "set");
        if (!body.sets.has(set)) c.fail(k + "set", "this body has no set '" + set + "'");
        if (body.sets.get(set).empty()) c.fail(k + "set", "set '" + set + "' is empty");
        const auto q = c.strings(k + "quantities");
        for (const auto& x : q) {
            const bool heat = thermal(x);
            if (heat ? !has_heat : !has_mechanics)
                c.fail(k + "quantities", "the scene computes no " + x +
                                             (heat ? " (no conduction)" : " (no mechanics)"));
        }
        measures_.push_back({name, body.sets.get(set), q});
    }
}

std::vector<core::SeriesColumn> SetMeasures::columns() const {
    std::vector<core::SeriesColumn> out;
    for (const Measure& m : measures_)
        for (const std::string& q : m.quantities) {
            const std::string base = m.name + "." + q;
            if (q == "strain") {
                for (const char* a : {"xx", "yy", "zz"})
                    out.push_back({base + "_" + a, "-", base + "_" + a});
                continue;
            }
            if (q == "temperature_gradient" || q == "heat_flow") {
                const bool g = q == "temperature_gradient";
                out.push_back({g ? base + "_z" : base, g ? "K/m" : "W", g ? base + "_z" : base});
                continue;
            }
            if (q == "temperature") {
                for (const char* stat : {"mean", "min", "max"})
                    out.push_back(
                        {base + "_" + stat, "K", base + "_" + stat + "_C", 1.0, -kZeroCelsius});
                continue;
            }
            for (const char* a : kAxes)
                for (const char* stat : {"mean", "min", "max", "sum"}) {
                    if (std::string(stat) == "sum" && q != "force") continue;
                    const std::string n = base + "_" + a + "_" + stat;
                    out.push_back({n, unit_of(q), n});
                }
        }
    return out;
}

void SetMeasures::add_row(std::vector<double>& row, const mechanics::ElementState* s,
                          const std::vector<Vec3>& x0, const std::vector<double>* temp,
                          const HeatInto& heat_into) const {
    for (const Measure& m : measures_)
        for (const std::string& q : m.quantities) {
            if (q == "heat_flow") {
                row.push_back(heat_into(m.set));
                continue;
            }
            if (q == "temperature_gradient") {
                row.push_back(slope(
                    m.set, [&](Index i) { return x0[i].z(); },
                    [&](Index i) { return (*temp)[i]; }));
                continue;
            }
            if (q == "strain") {
                for (int a = 0; a < 3; ++a)
                    row.push_back(slope(
                        m.set, [&](Index i) { return x0[i][a]; },
                        [&](Index i) { return s->x[i][a] - x0[i][a]; }));
                continue;
            }
            if (q == "temperature") {
                double sum = 0.0, lo = kInf, hi = -kInf;
                for (const Index i : m.set) {
                    const double t = (*temp)[i];
                    sum += t;
                    lo = std::min(lo, t);
                    hi = std::max(hi, t);
                }
                row.insert(row.end(), {sum / static_cast<double>(m.set.size()), lo, hi});
                continue;
            }
            for (int a = 0; a < 3; ++a) {
                double sum = 0.0, lo = kInf, hi = -kInf;
                for (const Index i : m.set) {
                    const double v = q == "displacement" ? s->x[i][a] - x0[i][a]
                                     : q == "velocity"   ? s->v[i][a]
                                                         : s->f[i][a];
                    sum += v;
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
                row.insert(row.end(), {sum / static_cast<double>(m.set.size()), lo, hi});
                if (q == "force") row.push_back(sum);
            }
        }
}

} // namespace abrade::coupling
