#include "thermal/conduction_calibration.hpp"

#include "core/errors.hpp"

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace abrade::thermal {

std::vector<double> steady_state(const ThermalNetwork& net, std::vector<double> t,
                                 const std::vector<Index>& held, double span) {
    const auto n = static_cast<size_t>(net.size());
    std::vector<Index> start, column;
    std::vector<double> value;
    net.jacobian(t.data(), start, column, value);
    // The conducting links, from the free rows (a held row lists none).
    std::vector<std::vector<Index>> links(n);
    for (size_t e = 0; e < n; ++e)
        for (auto p = static_cast<size_t>(start[e]) + 1; p < static_cast<size_t>(start[e + 1]); ++p)
            if (value[p] != 0.0) {
                links[e].push_back(column[p]);
                links[static_cast<size_t>(column[p])].push_back(static_cast<Index>(e));
            }
    std::vector<unsigned char> seen(n, 0);
    std::vector<Index> queue = held, free, slot(n, -1);
    for (const Index e : held)
        seen[static_cast<size_t>(e)] = 1;
    for (size_t q = 0; q < queue.size(); ++q)
        for (const Index o : links[static_cast<size_t>(queue[q])]) {
            if (seen[static_cast<size_t>(o)]) continue;
            seen[static_cast<size_t>(o)] = 1;
            slot[static_cast<size_t>(o)] = static_cast<Index>(free.size());
            free.push_back(o);
            queue.push_back(o);
        }
    std::vector<double> rate(n);
    Eigen::VectorXd b(static_cast<Eigen::Index>(free.size()));
    for (int iteration = 0; iteration < 50; ++iteration) {
        if (iteration > 0) net.jacobian(t.data(), start, column, value);
        net.rhs(t.data(), rate.data());
        std::vector<Eigen::Triplet<double>> entries;
        for (size_t r = 0; r < free.size(); ++r) {
            const auto e = static_cast<size_t>(free[r]);
            b[static_cast<Eigen::Index>(r)] = -rate[e];
            for (Index p = start[e]; p < start[e + 1]; ++p) {
                const Index c = slot[static_cast<size_t>(column[static_cast<size_t>(p)])];
                if (c >= 0 && value[static_cast<size_t>(p)] != 0.0)
                    entries.emplace_back(static_cast<int>(r), static_cast<int>(c),
                                         value[static_cast<size_t>(p)]);
            }
        }
        Eigen::SparseMatrix<double> a(static_cast<Eigen::Index>(free.size()),
                                      static_cast<Eigen::Index>(free.size()));
        a.setFromTriplets(entries.begin(), entries.end());
        Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
        if (lu.info() != Eigen::Success)
            throw NumericalError("conduction test: the steady network's matrix is singular");
        const Eigen::VectorXd dt = lu.solve(b);
        double largest = 0.0;
        for (size_t r = 0; r < free.size(); ++r) {
            t[static_cast<size_t>(free[r])] += dt[static_cast<Eigen::Index>(r)];
            largest = std::max(largest, std::abs(dt[static_cast<Eigen::Index>(r)]));
        }
        if (largest <= 1e-12 * span) return t;
    }
    throw NumericalError("conduction test: Newton's method did not reach the steady state in 50 "
                         "iterations (a conductivity table too steep?)");
}

ConductionResult virtual_conduction_test(const core::Body& bar, const Material& material,
                                         double ratio) {
    if (bar.shape.kind != core::ShapeKind::Box)
        throw std::invalid_argument("the conduction test needs a box (a bar along z)");
    const double cold = 293.15, hot = 393.15; // constant-K tables make the span irrelevant
    const double height = bar.shape.size.z();
    const double area = bar.shape.size.x() * bar.shape.size.y();
    ThermalNetwork net(bar, material, ratio);
    const auto bottom = exposed_area(bar, {"bottom"}), top = exposed_area(bar, {"top"});
    std::vector<double> t0(bar.elements.size(), 0.5 * (cold + hot));
    std::vector<Index> fixed;
    for (Index i = 0; i < bar.elements.size(); ++i) {
        if (bottom[i] > 0)
            t0[i] = hot, fixed.push_back(i);
        else if (top[i] > 0)
            t0[i] = cold, fixed.push_back(i);
    }
    net.set_fixed(fixed);
    const std::vector<double> t = steady_state(net, t0, fixed, hot - cold);
    const auto& x = bar.elements.position;

    ConductionResult out;
    const double mid = 0.5 * height;
    for (Index k = 0; k < static_cast<Index>(bar.beams.i.size()); ++k) {
        const Index a = bar.beams.i[k], b = bar.beams.j[k];
        const bool crosses = (x[a].z() < mid) != (x[b].z() < mid);
        if (!crosses) continue;
        const Index low = x[a].z() < mid ? a : b, high = low == a ? b : a;
        out.heat_flow += net.conductance(k, t[low], t[high]) * (t[low] - t[high]);
    }
    // Least-squares line T = c0 + c1 z over the middle half (elements with a beam).
    double n = 0, sz = 0, st = 0, szz = 0, szt = 0;
    for (Index i = 0; i < bar.elements.size(); ++i) {
        const double z = x[i].z();
        if (z < 0.25 * height || z > 0.75 * height || !net.connected(i)) continue;
        n += 1;
        sz += z;
        st += t[i];
        szz += z * z;
        szt += z * t[i];
    }
    const double slope = (n * szt - sz * st) / (n * szz - sz * sz);
    const double intercept = (st - slope * sz) / n;
    // The profile: mean temperature of slices one mean diameter thick, against the line.
    const double slice = 2.0 * bar.report.mean_radius;
    const auto n_slices = static_cast<size_t>(std::ceil(0.5 * height / slice));
    std::vector<double> sum_t(n_slices, 0.0), sum_z(n_slices, 0.0), count(n_slices, 0.0);
    for (Index i = 0; i < bar.elements.size(); ++i) {
        const double z = x[i].z();
        if (z < 0.25 * height || z >= 0.75 * height || !net.connected(i)) continue;
        const auto k = std::min(n_slices - 1, static_cast<size_t>((z - 0.25 * height) / slice));
        sum_t[k] += t[i];
        sum_z[k] += z;
        count[k] += 1;
    }
    for (size_t k = 0; k < n_slices; ++k) {
        if (count[k] == 0) continue;
        const double mean_t = sum_t[k] / count[k], mean_z = sum_z[k] / count[k];
        out.profile_deviation = std::max(
            out.profile_deviation, std::abs(mean_t - intercept - slope * mean_z) / (hot - cold));
    }
    out.conductivity = out.heat_flow / (area * -slope);
    return out;
}

ThermalCalibration calibrate_thermal_radius(const std::vector<core::Body>& bars,
                                            const Material& material, double target) {
    // K is proportional to r_th^2 (a linear network), so one pass over the bars gives it.
    const double trial = 0.5;
    double mean = 0.0;
    for (const core::Body& bar : bars)
        mean += virtual_conduction_test(bar, material, trial).conductivity /
                static_cast<double>(bars.size());
    ThermalCalibration c;
    c.ratio = trial * std::sqrt(target / mean);
    for (const core::Body& bar : bars) {
        c.checks.push_back(virtual_conduction_test(bar, material, c.ratio));
        c.mean_conductivity += c.checks.back().conductivity / static_cast<double>(bars.size());
    }
    return c;
}

} // namespace abrade::thermal
