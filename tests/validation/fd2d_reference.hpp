#pragma once
// An independent continuum reference for the paper's plane 2D thermal problem:
// finite volumes on a square grid over the lower part of a disk (radius R, centre at
// (0, R)), temperature-dependent K (at the face, from the mean of its two cells, as
// in the DEM, taken as the mean of the two cells' K, equal within a table segment)
// and c_p, flux q into the bottom faces of the columns |x| <= a,
// convection h on the other exposed faces, insulated cut at z = z_max, explicit
// Euler at 0.9 of its stability limit. Used only by the tests.
#include "thermal/property_table.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace abrade::test {

struct Fd2dResult {
    double peak_C = 0.0;         ///< largest cell temperature
    double surface_peak_C = 0.0; ///< extrapolated to the heated surface on the axis
    double isotherm_um = 0.0;    ///< highest point of the 200 C isotherm on the axis
    long steps = 0;
};

inline Fd2dResult fd2d_disk(double radius, double half_length, double q, double h, double t_end,
                            double dx, const thermal::PropertyTable& k,
                            const thermal::PropertyTable& cp, double density, double t0 = 293.15,
                            double z_max = 180e-6) {
    const int nx = static_cast<int>(std::ceil(2 * radius / dx)), nz = static_cast<int>(z_max / dx);
    auto cx = [&](int i) { return -radius + (i + 0.5) * dx; };
    auto cz = [&](int j) { return (j + 0.5) * dx; };
    std::vector<unsigned char> in(static_cast<size_t>(nx) * nz, 0);
    auto at = [&](int i, int j) { return static_cast<size_t>(j) * nx + i; };
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i) {
            const double x = cx(i), z = cz(j) - radius;
            in[at(i, j)] = x * x + z * z <= radius * radius;
        }
    std::vector<double> t(in.size(), t0), rate(in.size(), 0.0), kc(in.size(), 0.0);
    const double alpha_max = k(t0) / (density * cp(t0)); // K falls and c_p rises with T
    const double dt = 0.9 * dx * dx / (4 * alpha_max);
    Fd2dResult out;
    for (double time = 0; time < t_end; time += dt, ++out.steps) {
        const double step = std::min(dt, t_end - time);
        for (size_t c = 0; c < t.size(); ++c)
            if (in[c]) kc[c] = k(t[c]);
        for (int j = 0; j < nz; ++j)
            for (int i = 0; i < nx; ++i) {
                const size_t c = at(i, j);
                if (!in[c]) continue;
                double p = 0.0; // W per unit thickness
                const int ni[4] = {i - 1, i + 1, i, i};
                const int nj[4] = {j, j, j - 1, j + 1};
                for (int f = 0; f < 4; ++f) {
                    const bool inside = ni[f] >= 0 && ni[f] < nx && nj[f] >= 0 && nj[f] < nz &&
                                        in[at(ni[f], nj[f])];
                    if (inside) {
                        const size_t o = at(ni[f], nj[f]);
                        p += 0.5 * (kc[c] + kc[o]) * (t[o] - t[c]); // (dx / dx) cancels
                    } else if (nj[f] >= nz) {
                        // insulated cut
                    } else if (f == 2 && std::abs(cx(i)) <= half_length) {
                        p += q * dx;
                    } else {
                        p -= h * dx * (t[c] - t0);
                    }
                }
                rate[c] = p / (density * cp(t[c]) * dx * dx);
            }
        for (size_t c = 0; c < t.size(); ++c)
            if (in[c]) t[c] += step * rate[c];
    }
    const int axis = static_cast<int>(radius / dx); // column nearest x = 0
    for (size_t c = 0; c < t.size(); ++c)
        if (in[c]) out.peak_C = std::max(out.peak_C, t[c] - 273.15);
    int j0 = 0;
    while (j0 < nz && !in[at(axis, j0)])
        ++j0;
    // Linear extrapolation from the two lowest cells to the surface z = cz(j0) - dx/2.
    const double t1 = t[at(axis, j0)], t2 = t[at(axis, j0 + 1)];
    out.surface_peak_C = t1 + 0.5 * (t1 - t2) - 273.15;
    for (int j = j0; j + 1 < nz; ++j) {
        const double a = t[at(axis, j)] - 273.15, b = t[at(axis, j + 1)] - 273.15;
        if (a >= 200.0 && b < 200.0) {
            out.isotherm_um = 1e6 * (cz(j) + (a - 200.0) / (a - b) * dx);
            break;
        }
    }
    return out;
}

} // namespace abrade::test
