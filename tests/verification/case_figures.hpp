#pragma once
// Figures the verification tests read from cases: the secant thermal strain an
// expansion table gives, and E and nu of a tensile run (the platen's stress over the
// gauge's axial strain, its lateral over its axial strain).
#include "core/case_file.hpp"
#include "tests/test_util.hpp"

#include <cstddef>
#include <filesystem>
#include <string>

namespace abrade::test {

// At t_c (degC), by linear interpolation of alpha_s between the table's points.
inline double secant_strain(const core::CaseFile& c, double t_c) {
    const auto t = c.reals("material.expansion_temperatures");
    const auto a = c.reals("material.expansion_coefficients");
    double alpha = a.front();
    if (t_c >= t.back()) alpha = a.back();
    for (size_t k = 1; k < t.size(); ++k)
        if (t_c >= t[k - 1] && t_c <= t[k])
            alpha = a[k - 1] + (a[k] - a[k - 1]) * (t_c - t[k - 1]) / (t[k] - t[k - 1]);
    return alpha * (t_c - c.real("material.expansion_reference"));
}

struct TensileModuli {
    double youngs_modulus, poisson;
};
// From a tensile run's series.csv (measures `platen` with force, `gauge` with strain)
// over the section `area`.
inline TensileModuli tensile_moduli(const std::filesystem::path& series, double area,
                                    const std::string& platen = "top",
                                    const std::string& gauge = "middle") {
    const double ez = csv_last(series, gauge + ".strain_zz");
    const double e = -csv_last(series, platen + ".force_z_sum") / area / ez;
    const double nu =
        -0.5 * (csv_last(series, gauge + ".strain_xx") + csv_last(series, gauge + ".strain_yy")) /
        ez;
    return {e, nu};
}

} // namespace abrade::test
