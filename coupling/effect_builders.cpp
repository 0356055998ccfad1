#include "coupling/effect_builders.hpp"

#include "coupling/scene.hpp"
#include "mechanics/load_shares.hpp"
#include "thermal/contact_radius.hpp"

#include <cmath>

namespace abrade::coupling {

using namespace mechanics;

// The builders: each adds its effect to the scene's parts (scene.hpp).
void build_beams(Scene& s) {
    const auto& c = s.c;
    s.mech->beams = std::make_unique<CohesiveBeams>(s.body.beams, s.body.elements,
                                                    BeamSection{c.real("micro.radius_ratio"),
                                                                c.real("micro.youngs_modulus"),
                                                                c.real("micro.poisson")});
}

// Two-zone: a beam is in the bottom zone when both its ends are; it takes the hot
// E_mu, and only bottom-zone beams break.
void build_two_zone(Scene& s) {
    CohesiveBeams& b = *s.mech->beams;
    std::vector<unsigned char> bottom(static_cast<size_t>(s.body.elements.size()), 0);
    for (const Index i : s.body.sets.get("bottom_zone"))
        bottom[i] = 1;
    s.breakable_beams.assign(static_cast<size_t>(b.size()), 0);
    for (Index k = 0; k < b.size(); ++k) {
        if (!bottom[b.first()[k]] || !bottom[b.second()[k]]) continue;
        b.set_youngs_modulus(k, s.c.real("micro.youngs_modulus_hot"));
        s.breakable_beams[k] = 1;
    }
}

void build_failure(Scene& s) {
    CohesiveBeams& b = *s.mech->beams;
    const double strength = s.c.real("micro.failure_constant") * s.c.real("micro.failure_stress");
    const std::string criterion = s.c.string("micro.failure_criterion");
    const double m = s.c.real("micro.compressive_ratio");
    if (criterion == "element_stress")
        b.set_element_stress_criterion(m, core::volume_shares(s.body),
                                       static_cast<int>(s.c.integer("micro.stress_rings")));
    else if (criterion != "von_mises")
        b.set_failure_criterion(criterion == "coulomb_mohr" ? FailureCriterion::CoulombMohr
                                                            : FailureCriterion::AxialCoulombMohr,
                                m);
    const std::string set = s.c.string("micro.failure_set");
    if (!set.empty()) { // only beams with both ends in it, and in the two-zone's zone
        if (!s.body.sets.has(set))
            s.c.fail("micro.failure_set", "this body has no set '" + set + "'");
        std::vector<unsigned char> in(static_cast<size_t>(s.body.elements.size()), 0);
        for (const Index i : s.body.sets.get(set))
            in[static_cast<size_t>(i)] = 1;
        if (s.breakable_beams.empty()) s.breakable_beams.assign(static_cast<size_t>(b.size()), 1);
        for (Index k = 0; k < b.size(); ++k)
            if (!in[static_cast<size_t>(b.first()[k])] || !in[static_cast<size_t>(b.second()[k])])
                s.breakable_beams[static_cast<size_t>(k)] = 0;
    }
    for (Index k = 0; k < b.size(); ++k)
        if (s.breakable_beams.empty() || s.breakable_beams[k]) b.set_strength(k, strength);
    s.failure = true;
}

void build_plane_contact(Scene& s) {
    s.mech->laws.plane = PlaneContact{s.workpieces};
}
void build_friction(Scene& s) {
    s.mech->laws.friction = TangentialFriction(s.mech->contact);
}
void build_pair_contact(Scene& s) {
    s.mech->laws.pairs = PairContact(s.mech->contact);
}
void build_adhesion(Scene& s) {
    s.mech->laws.adhesion = Adhesion(s.mech->contact);
}
void build_pair_friction(Scene& s) {
    s.mech->laws.pair_friction = PairFriction(s.mech->contact);
}

// The load on the pressure surface, shared by load.share (load_shares.hpp); those
// elements are held in x, y and rotation (the rigid wheel).
void build_load(Scene& s) {
    MechanicsStage& m = *s.mech;
    const auto& ps = s.body.sets.get("pressure_surface");
    const double r_ps = s.c.real_if("load.pressure_radius").value_or(s.body.shape.top_radius());
    m.total_load = s.c.real("load.pressure") * kPi * r_ps * r_ps;
    std::vector<double> share;
    if (s.c.string("load.share") == "boussinesq") {
        // The point force at the body's lowest point: where it settles on the workpiece.
        const auto& e = s.body.elements;
        Index low = 0;
        for (Index i = 1; i < e.size(); ++i)
            if (e.position[i].z() - e.radius[i] < e.position[low].z() - e.radius[low]) low = i;
        const Vec3 point = e.position[low] - Vec3(0, 0, e.radius[low]);
        std::vector<Vec3> centre;
        std::vector<double> radius;
        for (const Index i : ps) {
            centre.push_back(e.position[i]);
            radius.push_back(e.radius[i]);
        }
        share = boussinesq_shares(centre, radius, point);
    }
    for (size_t k = 0; k < ps.size(); ++k) {
        const Index i = ps[k];
        // Equal: the load over the count, as it always was (the paper's cases' bits).
        const double f =
            share.empty() ? m.total_load / static_cast<double>(ps.size()) : m.total_load * share[k];
        m.load[i] = Vec3(0, 0, -f);
        m.s.fixed[i] = FixX | FixY | FixRotation;
    }
}

void build_servo_descent(Scene& s) {
    MechanicsStage& m = *s.mech;
    std::vector<unsigned char> bonded;
    if (m.beams) {
        bonded.assign(static_cast<size_t>(m.s.size()), 0);
        for (Index k = 0; k < m.beams->size(); ++k) {
            bonded[static_cast<size_t>(m.beams->first()[k])] = 1;
            bonded[static_cast<size_t>(m.beams->second()[k])] = 1;
        }
    }
    const double tau = s.c.real_if("load.descent_time").value_or(0.1 * m.wave_transit_s);
    m.descent.emplace(2, m.total_load, s.c.real("load.descent_speed"), tau, std::move(bonded));
}

void build_settling(Scene& s) {
    MechanicsStage::Settling p;
    const double transit = s.mech->wave_transit_s;
    p.ramp_time = s.c.real_if("settle.ramp_time").value_or(10 * transit);
    p.max_time = s.c.real_if("settle.max_time").value_or(100 * transit);
    p.damping = s.c.real("settle.damping");
    p.tolerance = s.c.real("settle.tolerance");
    p.share = s.c.real("settle.share");
    p.failure = s.c.boolean("settle.failure");
    p.check_interval = s.c.integer("settle.check_interval");
    // Hertz: a = (3 F R / 4 E*)^(1/3), 1 / E* = (1 - nu1^2) / E1 + (1 - nu2^2) / E2.
    const double n1 = s.c.real("material.poisson"), n2 = s.c.real("workpiece.poisson");
    p.e_star = 1.0 / ((1 - n1 * n1) / s.c.reals("material.youngs_modulus").front() +
                      (1 - n2 * n2) / s.c.real("workpiece.youngs_modulus"));
    const auto kind = s.body.shape.kind;
    if (s.mech->total_load > 0 && (kind == core::ShapeKind::HalfSphere ||
                                   kind == core::ShapeKind::Cap || kind == core::ShapeKind::Sphere))
        p.hertz_radius = thermal::hertz_radius(s.mech->total_load, s.body.shape.radius, p.e_star);
    s.mech->settling = p;
}

void build_melting(Scene& s) {
    s.melting = s.c.real("material.melting_temperature") + kZeroCelsius;
}

void build_debris_removal(Scene& s) {
    s.sweep = true;
}

void build_conduction(Scene& s) {
    s.heat.emplace(s.c, s.body);
}
void build_flux(Scene& s) {
    s.heat->add_imposed_flux(s.c, s.body);
}
void build_convection(Scene& s) {
    s.heat->add_convection(s.c, s.body);
}
void build_cut_sink(Scene& s) {
    s.heat->add_cut_sink(s.body);
}
void build_contact_flux(Scene& s) {
    thermal::ContactFlux f;
    f.q = s.c.real("thermal.contact_flux");
    f.radius = s.body.elements.radius;
    s.heat->add_source(std::move(f));
}
void build_friction_heating(Scene& s) {
    thermal::FrictionHeating f;
    f.partition = 1.0 - s.c.real("thermal.heat_partition");
    f.power.assign(static_cast<size_t>(s.body.elements.size()), 0.0);
    s.mech->track_friction_work();
    s.heat->add_source(std::move(f));
}
void build_interface_limit(Scene& s) {
    s.heat->set_interface_limit(s.c.real("workpiece.melting_temperature") + kZeroCelsius);
}
void build_contact_conduction(Scene& s) {
    s.heat->contact_conduction = true;
    if (s.c.string("contact.conduction_radius") == "hertz")
        s.heat->contact_radius = thermal::ContactRadius::hertz(
            s.c.real("contact.stiffness"), s.c.reals("material.youngs_modulus").front(),
            s.c.real("material.poisson"));
}
void build_temperature_stiffness(Scene& s) {
    s.beam_temperature.set_stiffness_table(s.c);
}
void build_temperature_strength(Scene& s) {
    s.beam_temperature.set_strength_table(s.c, s.breakable_beams);
}
void build_ductile_transition(Scene& s) {
    s.mech->beams->set_ratio_per_beam();
    s.beam_temperature.set_ratio_table(s.c);
}
void build_thermal_expansion(Scene& s) {
    const mechanics::CohesiveBeams& b = *s.mech->beams;
    std::vector<double> rest(static_cast<size_t>(b.size()));
    for (Index k = 0; k < b.size(); ++k)
        rest[static_cast<size_t>(k)] = b.rest_length(k);
    s.beam_temperature.set_expansion_table(s.c, std::move(rest));
}

} // namespace abrade::coupling
