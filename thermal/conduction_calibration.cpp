#include "thermal/conduction_calibration.hpp"

#include "thermal/cvode_solver.hpp"

#include <cmath>
#include <stdexcept>

namespace abrade::thermal {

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
    // Steady state: many diffusion times of the bar.
    const double alpha =
        material.conductivity(cold) / (material.density * material.heat_capacity(cold));
    CvodeSolver cv(net, t0, 0.0, {1e-8, 1e-8, 1000000});
    cv.advance(6.0 * height * height / alpha); // slowest mode decays as exp(-pi^2 alpha t / H^2)
    const auto& t = cv.temperatures();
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
