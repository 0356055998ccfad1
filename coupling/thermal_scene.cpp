#include "coupling/thermal_scene.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace abrade::coupling {

namespace {

bool has(const std::vector<std::string>& effects, const std::string& e) {
    return std::find(effects.begin(), effects.end(), e) != effects.end();
}

thermal::PropertyTable table(const core::CaseFile& c, const std::string& key) {
    const auto t = c.reals("material.temperatures");
    const auto v = c.reals(key);
    if (v.size() != t.size())
        c.fail(key, "expected " + std::to_string(t.size()) +
                        " values, one per material.temperatures entry");
    std::vector<double> kelvin;
    for (const double x : t)
        kelvin.push_back(x + kZeroCelsius);
    try {
        return thermal::PropertyTable(kelvin, v);
    } catch (const std::invalid_argument& e) {
        c.fail("material.temperatures", e.what());
    }
}

std::string contact_part(const core::Shape& s) {
    switch (s.kind) {
    case core::ShapeKind::Disk:
        return "rim";
    case core::ShapeKind::Box:
    case core::ShapeKind::Cylinder:
        return "bottom";
    default:
        return "sphere";
    }
}

std::vector<std::string> curved_parts(const core::Shape& s) {
    std::vector<std::string> out;
    for (const auto& p : s.part_names())
        if (p == "sphere" || p == "rim" || p == "side") out.push_back(p);
    return out;
}

void check_part(const core::CaseFile& c, const std::string& key, const core::Shape& shape,
                const std::string& part) {
    const auto names = shape.part_names();
    if (std::find(names.begin(), names.end(), part) != names.end()) return;
    std::string list;
    for (const auto& n : names)
        list += (list.empty() ? "" : ", ") + n;
    c.fail(key, "shape '" + core::to_string(shape.kind) + "' has no boundary part '" + part +
                    "'; its parts: " + list);
}

} // namespace

void check_thermal_keys(const core::CaseFile& c, const core::Shape& shape,
                        const std::vector<std::string>& effects) {
    for (const char* e : {"flux", "convection"})
        if (has(effects, e) && !has(effects, "conduction"))
            c.fail("effects.list", std::string("effect '") + e +
                                       "' needs effect 'conduction' (heat has nowhere to go)");
    if (has(effects, "flux") && c.real("thermal.flux") <= 0)
        c.fail(c.has("thermal.flux") ? "thermal.flux" : "effects.list",
               "effect 'flux' needs thermal.flux > 0");
    if (!effects.empty() && c.real("run.t_end") <= 0)
        c.fail(c.has("run.t_end") ? "run.t_end" : "effects.list",
               "a scene with effects needs run.t_end > 0");
    (void)table(c, "material.conductivity");
    (void)table(c, "material.heat_capacity");
    if (c.has("thermal.flux_part"))
        check_part(c, "thermal.flux_part", shape, c.string("thermal.flux_part"));
    for (const auto& p : c.strings("thermal.convective_parts"))
        check_part(c, "thermal.convective_parts", shape, p);
}

void check_thermal_sets(const core::CaseFile& c, const core::Body& body) {
    for (const std::string& name : c.strings("thermal.fixed_sets")) {
        if (!body.sets.has(name)) {
            std::string known;
            for (const auto& n : body.sets.names())
                known += (known.empty() ? "" : ", ") + n;
            c.fail("thermal.fixed_sets",
                   "no set named '" + name + "' (sets of this body: " + known + ")");
        }
        if (body.sets.get(name).empty())
            c.fail("thermal.fixed_sets", "set '" + name + "' is empty");
    }
}

std::unique_ptr<thermal::TemperatureSolver> ThermalScene::make_solver(std::vector<double> start,
                                                                      double t0) const {
    if (explicit_solver)
        return std::make_unique<thermal::ExplicitSolver>(*network, std::move(start), t0);
    return std::make_unique<thermal::CvodeSolver>(*network, std::move(start), t0, cvode);
}

ThermalScene build_thermal_scene(const core::CaseFile& c, const core::Body& body,
                                 const std::vector<std::string>& effects) {
    ThermalScene scene;
    thermal::Material m;
    m.density = c.real("material.density");
    m.conductivity = table(c, "material.conductivity");
    m.heat_capacity = table(c, "material.heat_capacity");
    scene.network =
        std::make_unique<thermal::ThermalNetwork>(body, m, c.real("thermal.radius_ratio"));
    scene.initial = c.real("thermal.initial_temperature") + kZeroCelsius;
    scene.cvode.rtol = c.real("thermal.rtol");
    scene.cvode.max_steps = c.integer("thermal.max_steps");
    scene.cvode.atol = c.real("thermal.atol");
    scene.explicit_solver = c.string("thermal.solver") == "explicit";
    scene.cvode.linear_solver = c.string("thermal.linear_solver") == "klu"
                                    ? thermal::LinearSolver::Klu
                                    : thermal::LinearSolver::Spgmr;
    if (scene.cvode.linear_solver == thermal::LinearSolver::Klu && body.elements.size() > 20000)
        std::cerr << "abrade: warning: thermal.linear_solver = \"klu\" on " << body.elements.size()
                  << " elements: the direct factors fill in (measured 300x slower than spgmr on "
                     "the 41,671-element half sphere, README)\n";

    if (has(effects, "flux")) {
        std::string part = c.string("thermal.flux_part");
        if (part.empty()) part = contact_part(body.shape);
        const auto on_part = thermal::exposed_area(body, {part});
        const bool strip = c.string("thermal.flux_region") == "strip";
        const double half = c.real("thermal.flux_half_length"), a = c.real("thermal.flux_radius");
        const auto& x = body.elements.position;
        double sum_r2 = 0.0;
        for (Index i = 0; i < body.elements.size(); ++i) {
            if (on_part[i] <= 0) continue;
            const bool in = strip ? std::abs(x[i].x()) <= half
                                  : x[i].x() * x[i].x() + x[i].y() * x[i].y() <= a * a;
            // Only the side that faces the workpiece (below the body's mid height), and
            // only elements with a beam: a rattler of the packing could not pass the heat on.
            if (in && x[i].z() < 0.5 * body.shape.bbox_max().z() && scene.network->connected(i)) {
                scene.heated.push_back(i);
                sum_r2 += body.elements.radius[i] * body.elements.radius[i];
            }
        }
        if (scene.heated.empty())
            c.fail(strip ? "thermal.flux_half_length" : "thermal.flux_radius",
                   "no element lies in the heated region");
        const Vec3 ext = body.shape.bbox_max() - body.shape.bbox_min();
        scene.heated_area = strip ? 2 * half * ext.y() : kPi * a * a;
        std::vector<double> area(static_cast<size_t>(body.elements.size()), 0.0);
        for (const Index i : scene.heated)
            area[i] =
                scene.heated_area * body.elements.radius[i] * body.elements.radius[i] / sum_r2;
        scene.network->set_flux(c.real("thermal.flux"), std::move(area));
    }
    std::vector<Index> fixed; // the sets exist and are not empty: check_thermal_sets
    for (const std::string& name : c.strings("thermal.fixed_sets")) {
        const auto& idx = body.sets.get(name);
        fixed.insert(fixed.end(), idx.begin(), idx.end());
    }
    if (!fixed.empty()) scene.network->set_fixed(fixed);
    if (has(effects, "convection")) {
        auto parts = c.strings("thermal.convective_parts");
        if (parts.empty()) parts = curved_parts(body.shape);
        scene.network->set_convection(c.real("thermal.convection_h"),
                                      c.real("thermal.ambient_temperature") + kZeroCelsius,
                                      thermal::exposed_area(body, parts, scene.heated));
    }
    return scene;
}

nlohmann::json to_json(const thermal::CvodeStats& st) {
    return {{"steps", st.steps},
            {"rhs_evals", st.rhs_evals},
            {"linear_iterations", st.linear_iterations},
            {"preconditioner_setups", st.preconditioner_setups},
            {"error_test_failures", st.error_test_failures},
            {"nonlinear_failures", st.nonlinear_failures}};
}

double isotherm_height(const core::Body& body, const std::vector<double>& t, double level,
                       const std::vector<unsigned char>* broken) {
    double top = 0.0;
    const auto& x = body.elements.position;
    for (Index k = 0; k < body.beams.size(); ++k) {
        if (broken && (*broken)[k]) continue;
        const Index a = body.beams.i[k], b = body.beams.j[k];
        const double ta = t[a], tb = t[b];
        if ((ta >= level) == (tb >= level)) {
            if (ta >= level) top = std::max(top, std::max(x[a].z(), x[b].z()));
            continue;
        }
        const double w = (level - ta) / (tb - ta);
        top = std::max(top, x[a].z() + w * (x[b].z() - x[a].z()));
    }
    return top;
}

} // namespace abrade::coupling
