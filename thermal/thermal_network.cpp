#include "thermal/thermal_network.hpp"

#include <algorithm>
#include <stdexcept>

namespace abrade::thermal {

ThermalNetwork::ThermalNetwork(const core::Body& body, Material material,
                               double thermal_radius_ratio)
    : material_(std::move(material)), i_(body.beams.i), j_(body.beams.j) {
    const auto& e = body.elements;
    const Index n = e.size();
    double sum = 0.0;
    for (Index k = 0; k < n; ++k)
        sum += e.volume(k);
    volume_.resize(static_cast<size_t>(n));
    for (Index k = 0; k < n; ++k)
        volume_[k] = body.shape.volume() * e.volume(k) / sum;
    geometry_.resize(i_.size());
    for (size_t k = 0; k < i_.size(); ++k) {
        const double r = thermal_radius_ratio * 0.5 * (e.radius[i_[k]] + e.radius[j_[k]]);
        geometry_[k] = kPi * r * r / body.beams.length0[k];
    }
    inc_ = core::build_incidence(i_, j_, n);
    fixed_.assign(static_cast<size_t>(n), 0);
}

void ThermalNetwork::add_source(HeatSource source) {
    const auto at = std::upper_bound(
        sources_.begin(), sources_.end(), source,
        [](const HeatSource& a, const HeatSource& b) { return a.index() < b.index(); });
    sources_.insert(at, std::move(source));
}

void ThermalNetwork::set_fixed(const std::vector<Index>& elements) {
    for (const Index i : elements)
        fixed_[i] = 1;
    fixed_list_.clear();
    for (Index i = 0; i < size(); ++i)
        if (fixed_[i]) fixed_list_.push_back(i);
}

void ThermalNetwork::set_contacts(const std::vector<ContactPair>& pairs) {
    const auto n = static_cast<size_t>(size());
    std::vector<std::vector<std::pair<Index, double>>> rows(n);
    for (const ContactPair& c : pairs) {
        rows[static_cast<size_t>(c.i)].emplace_back(c.j, 2.0 * c.radius);
        rows[static_cast<size_t>(c.j)].emplace_back(c.i, 2.0 * c.radius);
    }
    c_offset_.assign(n + 1, 0);
    c_other_.clear();
    c_width_.clear();
    for (size_t e = 0; e < n; ++e) {
        std::sort(rows[e].begin(), rows[e].end());
        for (const auto& [other, width] : rows[e]) {
            c_other_.push_back(other);
            c_width_.push_back(width);
        }
        c_offset_[e + 1] = static_cast<Index>(c_other_.size());
    }
}

void ThermalNetwork::rhs(const double* t, double* rate) const {
    flows(t, rate, true);
}

void ThermalNetwork::power(const double* t, double* q) const {
    flows(t, q, false);
}

void ThermalNetwork::flows(const double* t, double* out, bool per_capacity) const {
    const Index n = size();
    phi_.resize(static_cast<size_t>(n));
    const PropertyTable& k_of_t = material_.conductivity;
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (Index e = 0; e < n; ++e)
            phi_[e] = k_of_t.antiderivative(t[e]);
#pragma omp for schedule(static)
        for (Index e = 0; e < n; ++e) {
            if (fixed_[e]) {
                out[e] = 0.0;
                continue;
            }
            double q = 0.0;
            int conducting = 0;
            for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
                const Index k = inc_.beam[p];
                if (!broken_.empty() && broken_[k]) continue;
                const Index other = i_[k] == e ? j_[k] : i_[k];
                q += geometry_[k] * (phi_[other] - phi_[e]);
                ++conducting;
            }
            if (!c_offset_.empty())
                for (Index p = c_offset_[e]; p < c_offset_[e + 1]; ++p) {
                    q += c_width_[p] * (phi_[c_other_[p]] - phi_[e]);
                    ++conducting;
                }
            for (const HeatSource& h : sources_)
                std::visit(
                    [&](const auto& src) {
                        if (!src.through_conduction || conducting > 0) q += src.rate(e, t[e]);
                    },
                    h);
            out[e] = per_capacity ? q / capacity(e, t[e]) : q;
        }
    }
}

void ThermalNetwork::jacobian_diagonal(const double* t, double* diag) const {
    const Index n = size();
#pragma omp parallel for schedule(static)
    for (Index e = 0; e < n; ++e) {
        if (fixed_[e]) {
            diag[e] = 0.0;
            continue;
        }
        // d/dT_e of g (Phi(T_o) - Phi(T_e)) is -g K(T_e).
        double g = 0.0;
        for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
            const Index k = inc_.beam[p];
            if (!broken_.empty() && broken_[k]) continue;
            g += geometry_[k];
        }
        if (!c_offset_.empty())
            for (Index p = c_offset_[e]; p < c_offset_[e + 1]; ++p)
                g += c_width_[p];
        const double d = g * material_.conductivity(t[e]) + source_slope(e);
        diag[e] = -d / capacity(e, t[e]);
    }
}

void ThermalNetwork::jacobian(const double* t, std::vector<Index>& row_start,
                              std::vector<Index>& column, std::vector<double>& value) const {
    const Index n = size();
    row_start.assign(static_cast<size_t>(n) + 1, 0);
    column.clear();
    value.clear();
    std::vector<std::pair<Index, double>> row; // (other end, conductance / K at the end)
    for (Index e = 0; e < n; ++e) {
        row.clear();
        if (!fixed_[e]) {
            for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
                const Index k = inc_.beam[p];
                const bool conducts = broken_.empty() || !broken_[k];
                row.emplace_back(i_[k] == e ? j_[k] : i_[k], conducts ? geometry_[k] : 0.0);
            }
            if (!c_offset_.empty())
                for (Index p = c_offset_[e]; p < c_offset_[e + 1]; ++p)
                    row.emplace_back(c_other_[p], c_width_[p]);
            std::sort(row.begin(), row.end());
        }
        // d/dT_o of g (Phi(T_o) - Phi(T_e)) is g K(T_o); d/dT_e is -g K(T_e).
        const double c = capacity(e, t[e]);
        double g_sum = 0.0;
        column.push_back(e);
        value.push_back(0.0);
        const size_t diagonal = value.size() - 1;
        for (size_t r = 0; r < row.size(); ++r) {
            const auto [other, g] = row[r];
            g_sum += g;
            if (r > 0 && row[r - 1].first == other) { // a contact across a broken beam
                value.back() += g * material_.conductivity(t[other]) / c;
                continue;
            }
            column.push_back(other);
            value.push_back(g * material_.conductivity(t[other]) / c);
        }
        if (!fixed_[e]) {
            const double d = g_sum * material_.conductivity(t[e]) + source_slope(e);
            value[diagonal] = -d / c;
        }
        row_start[static_cast<size_t>(e) + 1] = static_cast<Index>(column.size());
    }
}

double ThermalNetwork::explicit_limit(const double* t) const {
    std::vector<double> diag(static_cast<size_t>(size()));
    jacobian_diagonal(t, diag.data());
    double limit = kInf;
    // Gershgorin: the spectrum of the conduction operator lies within 2 |diag|.
    for (const double d : diag)
        if (d < 0) limit = std::min(limit, 2.0 / (2.0 * -d));
    return limit;
}

double ThermalNetwork::enthalpy(const double* t, double reference) const {
    double sum = 0.0;
    for (Index e = 0; e < size(); ++e)
        sum += material_.density * volume_[e] * material_.heat_capacity.integral(reference, t[e]);
    return sum;
}

double ThermalNetwork::conduction_into(const double* t, const std::vector<Index>& set) const {
    std::vector<unsigned char> in(static_cast<size_t>(size()), 0);
    for (const Index e : set)
        in[e] = 1;
    return conduction_into(t, set, in);
}

double ThermalNetwork::conduction_into(const double* t, const std::vector<Index>& set,
                                       const std::vector<unsigned char>& in) const {
    const PropertyTable& k_of_t = material_.conductivity;
    double q = 0.0;
    for (const Index e : set) {
        for (Index p = inc_.offset[e]; p < inc_.offset[e + 1]; ++p) {
            const Index k = inc_.beam[p];
            const Index other = i_[k] == e ? j_[k] : i_[k];
            if (in[other] || (!broken_.empty() && broken_[k])) continue;
            q += geometry_[k] * (k_of_t.antiderivative(t[other]) - k_of_t.antiderivative(t[e]));
        }
        if (!c_offset_.empty())
            for (Index p = c_offset_[e]; p < c_offset_[e + 1]; ++p)
                if (!in[c_other_[p]])
                    q += c_width_[p] *
                         (k_of_t.antiderivative(t[c_other_[p]]) - k_of_t.antiderivative(t[e]));
    }
    return q;
}

ThermalNetwork::BoundaryFlows ThermalNetwork::boundary_flows(const double* t) const {
    BoundaryFlows f;
    for (Index e = 0; e < size(); ++e) {
        if (fixed_[e]) continue;
        const bool conducts = connected(e);
        for (const HeatSource& h : sources_)
            std::visit(
                [&](const auto& src) {
                    if (src.through_conduction && !conducts) return;
                    const double p = src.rate(e, t[e]);
                    f.net += p;
                    if (p < 0) f.out += p;
                },
                h);
    }
    return f;
}

std::vector<double> exposed_area(const core::Body& body, const std::vector<std::string>& parts,
                                 const std::vector<Index>& exclude) {
    const auto names = body.shape.part_names();
    const auto areas = body.shape.part_areas();
    const auto& e = body.elements;
    const double tol = 0.5 * body.report.mean_radius;
    std::vector<unsigned char> skip(static_cast<size_t>(e.size()), 0);
    for (const Index i : exclude)
        skip[i] = 1;
    std::vector<double> out(static_cast<size_t>(e.size()), 0.0);
    for (const std::string& part : parts) {
        const auto it = std::find(names.begin(), names.end(), part);
        if (it == names.end()) throw std::invalid_argument("shape has no boundary part " + part);
        const auto p = static_cast<size_t>(it - names.begin());
        std::vector<Index> members;
        double sum_r2 = 0.0;
        for (Index i = 0; i < e.size(); ++i) {
            if (body.shape.part_distances(e.position[i])[p] + e.radius[i] >= -tol) {
                members.push_back(i);
                sum_r2 += e.radius[i] * e.radius[i];
            }
        }
        for (const Index i : members)
            if (!skip[i]) out[i] += areas[p] * e.radius[i] * e.radius[i] / sum_r2;
    }
    return out;
}

} // namespace abrade::thermal
