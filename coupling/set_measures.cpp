#include "coupling/set_measures.hpp"

#include "coupling/effect_registry.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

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
// The set's stretch: u = a + G X fitted by least squares in all three start
// coordinates at once, F = I + G, and the diagonal of U - I from F = R U (polar
// decomposition), so that a rigid rotation of the set (local damping does not keep
// the angular momentum) leaves it unchanged. A fit of each component against its own
// axis alone picks up the rotation through the set's correlation of X with Y, and
// the diagonal of G its square (measured: 1e-7 and 5e-9 of strain on a freely
// expanding cube).
Vec3 strain_diagonal(const std::vector<Index>& set, const std::vector<Vec3>& x0,
                     const std::vector<Vec3>& x) {
    // Centred about the set's mean start position, for a well-conditioned fit.
    Vec3 mean = Vec3::Zero(), umean = Vec3::Zero();
    for (const Index i : set) {
        mean += x0[i];
        umean += x[i] - x0[i];
    }
    mean /= static_cast<double>(set.size());
    umean /= static_cast<double>(set.size());
    Eigen::Matrix3d xx = Eigen::Matrix3d::Zero(), ux = Eigen::Matrix3d::Zero();
    for (const Index i : set) {
        const Vec3 d = x0[i] - mean, u = x[i] - x0[i] - umean;
        xx += d * d.transpose();
        ux += u * d.transpose();
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(xx);
    if (!lu.isInvertible()) return Vec3::Zero();
    const Eigen::Matrix3d g = lu.solve(ux.transpose()).transpose(); // G = UX^T (XX^T)^-1
    const Eigen::Matrix3d f = Eigen::Matrix3d::Identity() + g;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> c(f.transpose() * f);
    return (c.operatorSqrt() - Eigen::Matrix3d::Identity()).diagonal();
}
bool thermal(const std::string& q) {
    return q == "temperature" || q == "temperature_gradient" || q == "heat_flow";
}
} // namespace

void check_measure_keys(const core::CaseFile& c, const std::vector<std::string>& effects) {
    const bool has_mechanics = any_mechanical(effects), has_heat = listed(effects, "conduction");
    for (const std::string& name : c.names("measure")) {
        const std::string k = "measure." + name + ".";
        if (!c.has(k + "set")) c.fail(k + "quantities", "measure '" + name + "' needs a set");
        for (const auto& x : c.strings(k + "quantities")) {
            const bool heat = thermal(x);
            if (heat ? !has_heat : !has_mechanics)
                c.fail(k + "quantities", "the scene computes no " + x +
                                             (heat ? " (no conduction)" : " (no mechanics)"));
            if ((x == "beam_stress" || x == "stress") && !listed(effects, "beams"))
                c.fail(k + "quantities", "the scene has no beams (effect beams)");
        }
    }
}

SetMeasures::SetMeasures(const core::CaseFile& c, const core::Body& body,
                         const mechanics::CohesiveBeams* beams)
    : beams_(beams) {
    for (const std::string& name : c.names("measure")) {
        const std::string k = "measure." + name + ".";
        const std::string set = c.string(k + "set");
        if (!body.sets.has(set)) c.fail(k + "set", "this body has no set '" + set + "'");
        if (body.sets.get(set).empty()) c.fail(k + "set", "set '" + set + "' is empty");
        const auto q = c.strings(k + "quantities");
        Measure m{name, body.sets.get(set), q, {}, {}, {}, 0.0};
        const bool axial = std::find(q.begin(), q.end(), "beam_stress") != q.end();
        const bool virial = std::find(q.begin(), q.end(), "stress") != q.end();
        if (beams && (axial || virial)) {
            std::vector<unsigned char> in(static_cast<size_t>(body.elements.size()), 0);
            for (const Index i : m.set)
                in[static_cast<size_t>(i)] = 1;
            // beam_stress: the beams inside the set. stress (Love-Weber): sigma = (1 / V)
            // sum over beams of (-F_j) (x_j - x_i)^T, a beam with one end in the set
            // counted half; V the set's share of the body's volume (each element's in
            // proportion to its own, as the heat capacities).
            for (Index b = 0; b < beams->size(); ++b) {
                const int ends = in[static_cast<size_t>(beams->first()[b])] +
                                 in[static_cast<size_t>(beams->second()[b])];
                if (axial && ends == 2) m.beams.push_back(b);
                if (virial && ends > 0) {
                    m.virial_beams.push_back(b);
                    m.virial_share.push_back(0.5 * ends);
                }
            }
            if (axial && m.beams.empty())
                c.fail(k + "quantities", "no beam joins two elements of set '" + set + "'");
            if (virial && m.virial_beams.empty())
                c.fail(k + "quantities", "no beam has an end in set '" + set + "'");
            double all = 0.0, mine = 0.0;
            for (Index i = 0; i < body.elements.size(); ++i) {
                all += body.elements.volume(i);
                if (in[static_cast<size_t>(i)]) mine += body.elements.volume(i);
            }
            m.volume = body.shape.volume() * mine / all;
        }
        measures_.push_back(std::move(m));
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
            if (q == "stress") {
                for (const char* a : {"xx", "yy", "zz"})
                    out.push_back({base + "_" + a, "Pa", base + "_" + a + "_Pa"});
                continue;
            }
            if (q == "beam_stress") {
                for (const char* stat : {"mean", "min", "max"})
                    out.push_back({base + "_" + stat, "Pa", base + "_" + stat + "_Pa"});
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
            if (q == "beam_stress") {
                // Axial stress E (L - L0) / L0 of the intact beams inside the set.
                double sum = 0.0, lo = kInf, hi = -kInf;
                Index n = 0;
                for (const Index b : m.beams) {
                    if (beams_->broken()[b]) continue;
                    const double l = (s->x[beams_->second()[b]] - s->x[beams_->first()[b]]).norm();
                    const double l0 = beams_->rest_length(b);
                    const double sigma = beams_->youngs_modulus()[b] * (l - l0) / l0;
                    sum += sigma;
                    lo = std::min(lo, sigma);
                    hi = std::max(hi, sigma);
                    ++n;
                }
                if (n == 0) lo = hi = 0.0;
                row.insert(row.end(), {n > 0 ? sum / static_cast<double>(n) : 0.0, lo, hi});
                continue;
            }
            if (q == "stress") {
                // The beams' forces of the last force evaluation (tension > 0).
                Vec3 sigma = Vec3::Zero();
                for (size_t n = 0; n < m.virial_beams.size(); ++n) {
                    const Index b = m.virial_beams[n];
                    if (beams_->broken()[b]) continue;
                    const Vec3 d = s->x[beams_->second()[b]] - s->x[beams_->first()[b]];
                    sigma -= m.virial_share[n] * beams_->load_on_second(b).cwiseProduct(d);
                }
                sigma /= m.volume;
                row.insert(row.end(), {sigma.x(), sigma.y(), sigma.z()});
                continue;
            }
            if (q == "strain") {
                const Vec3 e = strain_diagonal(m.set, x0, s->x);
                row.insert(row.end(), {e.x(), e.y(), e.z()});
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
