#pragma once
// The secant thermal strain a case's expansion table gives, for the thermal
// expansion tests.
#include "core/case_file.hpp"

#include <cstddef>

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

} // namespace abrade::test
