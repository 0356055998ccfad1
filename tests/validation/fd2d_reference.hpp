#pragma once
// An independent continuum reference for the paper's plane 2D thermal problem:
// finite volumes on a square grid over the lower part of a disk (radius R, centre at
// (0, R)), temperature-dependent K (at the face, from the mean of its two cells, as
// in the DEM, taken as the mean of the two cells' K, equal within a table segment)
// and c_p, flux q into the bottom faces over |x| <= a,
// convection h on the other exposed faces, insulated cut at z = z_max, explicit
// Euler at 0.9 of its stability limit, on the half x > 0 (the problem is
// symmetric). Used only by the tests.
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
    // The problem is symmetric about x = 0: the half x > 0 is solved, its cut at
    // x = 0 insulated (the mirror cell's flux is zero by symmetry).
    const int nx = static_cast<int>(std::ceil(radius / dx)), nz = static_cast<int>(z_max / dx);
    auto cx = [&](int i) { return (i + 0.5) * dx; };
    auto cz = [&](int j) { return (j + 0.5) * dx; };
    auto inside = [&](int i, int j) {
        if (i < 0 || i >= nx || j < 0 || j >= nz) return false;
        const double x = cx(i), z = cz(j) - radius;
        return x * x + z * z <= radius * radius;
    };
    // The heated width of a bottom face: its overlap with the strip |x| <= a (a cell
    // astride the strip's edge takes its share, so the strip takes q 2a exactly).
    auto heated = [&](int i) {
        return std::max(0.0, std::min(cx(i) + 0.5 * dx, half_length) - (cx(i) - 0.5 * dx));
    };
    // The cells inside, numbered row by row, and each one's four faces (left,
    // right, below, above): a neighbour's number, or what the boundary there is.
    constexpr int kInsulated = -1, kFlux = -2, kConvection = -3;
    std::vector<int> number(static_cast<size_t>(nx) * nz, -1);
    std::vector<int> column, row;
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i)
            if (inside(i, j)) {
                number[static_cast<size_t>(j) * nx + i] = static_cast<int>(column.size());
                column.push_back(i);
                row.push_back(j);
            }
    const size_t n = column.size();
    std::vector<int> face(4 * n);
    std::vector<double> heat_in(n, 0.0); // W per unit thickness through the bottom face
    for (size_t c = 0; c < n; ++c) {
        const int i = column[c], j = row[c];
        const int ni[4] = {i - 1, i + 1, i, i};
        const int nj[4] = {j, j, j - 1, j + 1};
        for (int f = 0; f < 4; ++f) {
            int& out = face[4 * c + f];
            if (inside(ni[f], nj[f]))
                out = number[static_cast<size_t>(nj[f]) * nx + ni[f]];
            else if (ni[f] < 0 || nj[f] >= nz)
                out = kInsulated; // the symmetry plane, the insulated cut
            else if (f == 2 && heated(i) > 0.0)
                out = kFlux, heat_in[c] = q * heated(i);
            else
                out = kConvection;
        }
    }
    std::vector<double> t(n, t0), rate(n, 0.0), kc(n, 0.0);
    const double alpha_max = k(t0) / (density * cp(t0)); // K falls and c_p rises with T
    const double dt = 0.9 * dx * dx / (4 * alpha_max);
    Fd2dResult out;
    for (double time = 0; time < t_end; time += dt, ++out.steps) {
        const double step = std::min(dt, t_end - time);
        for (size_t c = 0; c < n; ++c)
            kc[c] = k(t[c]);
        for (size_t c = 0; c < n; ++c) {
            double p = 0.0; // W per unit thickness
            for (int f = 0; f < 4; ++f) {
                const int o = face[4 * c + f];
                if (o >= 0)
                    p += 0.5 * (kc[c] + kc[o]) * (t[o] - t[c]); // (dx / dx) cancels
                else if (o == kFlux)
                    p += heat_in[c];
                else if (o == kConvection)
                    p -= h * dx * (t[c] - t0);
            }
            rate[c] = p / (density * cp(t[c]) * dx * dx);
        }
        for (size_t c = 0; c < n; ++c)
            t[c] += step * rate[c];
    }
    for (size_t c = 0; c < n; ++c)
        out.peak_C = std::max(out.peak_C, t[c] - 273.15);
    // The axis: the column next to x = 0.
    int j0 = 0;
    while (j0 < nz && number[static_cast<size_t>(j0) * nx] < 0)
        ++j0;
    const auto t_axis = [&](int j) {
        return t[static_cast<size_t>(number[static_cast<size_t>(j) * nx])];
    };
    // Linear extrapolation from the two lowest cells to the surface z = cz(j0) - dx/2.
    const double t1 = t_axis(j0), t2 = t_axis(j0 + 1);
    out.surface_peak_C = t1 + 0.5 * (t1 - t2) - 273.15;
    for (int j = j0; j + 1 < nz; ++j) {
        const double a = t_axis(j) - 273.15, b = t_axis(j + 1) - 273.15;
        if (a >= 200.0 && b < 200.0) {
            out.isotherm_um = 1e6 * (cz(j) + (a - 200.0) / (a - b) * dx);
            break;
        }
    }
    return out;
}

} // namespace abrade::test
