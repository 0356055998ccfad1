#include "coupling/mechanics_stage.hpp"

#include "mechanics/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>

namespace abrade::coupling {

using namespace mechanics;

namespace {
double micro_density(const core::CaseFile& c, const core::Body& body) {
    double volume = 0.0;
    for (Index i = 0; i < body.elements.size(); ++i)
        volume += body.elements.volume(i);
    return c.real("micro.total_mass") / volume;
}
} // namespace

MechanicsStage::MechanicsStage(const core::CaseFile& c, const core::Body& body)
    : rho_mu(micro_density(c, body)) {
    s = ElementState::at_rest(body.elements, rho_mu);
    const std::vector<double> e = c.reals("initial.strain");
    strained_ = e[0] != 0 || e[1] != 0 || e[2] != 0;
    if (strained_)
        for (Index i = 0; i < s.size(); ++i)
            s.x[i] += s.x[i].cwiseProduct(Vec3(e[0], e[1], e[2]));
    rest_tolerance_ = c.real("run.rest_tolerance");
    rest_interval_ = c.integer("run.rest_check_interval");
    contact.stiffness = c.real("contact.stiffness");
    contact.restitution = c.real("contact.restitution");
    contact.friction = c.real("contact.friction");
    contact.friction_third = c.real("contact.friction_third_body");
    contact.adhesion = c.real("contact.adhesion");
    contact.adhesion_plane = c.real("contact.adhesion_workpiece");
    contact.adhesion_range = c.real("contact.adhesion_range");
    laws = ContactLaws(contact);
    load.assign(body.elements.size(), Vec3::Zero());
}

void MechanicsStage::finish(const core::CaseFile& c, const core::Body& body) {
    contacts = std::make_unique<WearContacts>(body.elements.radius, laws);
    contacts->set_restore_beams(beams.get());
    crit = critical_time_step(s, beams.get(), contact.stiffness);
    dt = c.real_if("run.dt").value_or(c.real("run.dt_factor") * crit.dt);
    if (dt > crit.dt)
        std::cerr << "abrade: warning: time step " << dt << " s is above the critical estimate "
                  << crit.dt << " s (element " << crit.element << ")\n";
    n_steps = static_cast<long>(std::ceil(c.real("run.t_end") / dt - 1e-9));
    double loads = total_load;
    for (const SetForce& f : set_forces)
        loads += f.largest();
    watch.emplace(loads, body.report.mean_radius, dt, crit);
    for (const PrescribedVelocity& v : velocities)
        v.hold(s);
    if (!set_forces.empty()) constant_load_ = load;
    escape.emplace(s.x, c.real("run.escape_distance"));
    if (rest_tolerance_ > 0 && loads == 0 &&
        std::none_of(s.fixed.begin(), s.fixed.end(), [](unsigned char f) { return f & 7; }))
        c.fail("run.rest_tolerance",
               "rest is judged against the reactions and loads: no condition holds a "
               "translation or loads the body");
    if (const char* nan = std::getenv("ABRADE_TEST_INJECT_NAN")) inject_nan_step_ = std::atol(nan);
}

// Against the mean of what holds or loads an element: its reaction where held, its
// load where loaded.
double MechanicsStage::out_of_balance() const {
    double worst = 0.0, reaction = 0.0;
    long held = 0;
    for (Index i = 0; i < s.size(); ++i) {
        if (load[i] != Vec3::Zero()) {
            reaction += load[i].norm();
            ++held;
        }
        Vec3 free = s.f[i], r = Vec3::Zero();
        for (int a = 0; a < 3; ++a)
            if (s.fixed[i] & (1 << a)) {
                r[a] = free[a];
                free[a] = 0.0;
            }
        if (s.fixed[i] & 7) {
            reaction += r.norm();
            ++held;
        }
        worst = std::max(worst, free.norm());
    }
    return reaction > 0 ? worst / (reaction / static_cast<double>(held)) : kInf;
}

void MechanicsStage::forces(const std::vector<unsigned char>& third, bool check_rest) {
    const Index n = s.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        s.f[i] = load[i];
        s.torque[i].setZero();
    }
    if (beams) beams->add_forces(s);
    contacts->add_forces(s, third, beams.get());
    if (check_rest) residual_ = out_of_balance();
    if (damping) damping_energy_ -= dt * damping->apply(s);
}

void MechanicsStage::update_load(double t) {
    if (set_forces.empty()) return;
    load = constant_load_;
    for (const SetForce& f : set_forces)
        f.add(load, t);
}

void MechanicsStage::start(const std::vector<unsigned char>& third) {
    // A strained start holds its beams' energy too.
    beam_energy0_ = strained_ && beams ? beams->strain_energy(s) : 0.0;
    watch->set_stored_at_start(contacts->elastic_energy(s, beams.get()) + beam_energy0_);
    update_load(0.0);
    forces(third);
}

void MechanicsStage::step(long step, double t, const std::vector<unsigned char>& third) {
    const IntegratorSettings settings{dt, 0.0};
    for (const PrescribedVelocity& v : velocities)
        v.apply(s, t - 0.5 * dt);
    update_load(t);
    kick_drift(s, settings);
    forces(third, rest_tolerance_ > 0 && step % rest_interval_ == 0);
    if (step == inject_nan_step_) s.f[s.size() / 2].x() = std::numeric_limits<double>::quiet_NaN();
    kick(s, settings);
}

void MechanicsStage::after_step(long step, double t) {
    double moving = 0.0; // what the prescribed velocities put in
    for (const PrescribedVelocity& v : velocities)
        moving += v.power(s);
    watch->check(step, t, step % 10 == 0 || step == n_steps, s, load, beams.get(), moving);
    escape->apply(s);
}

void MechanicsStage::save(core::StateWriter& out) const {
    s.save(out);
    if (damping) out.real("damping_energy", damping_energy_);
}

void MechanicsStage::restore(const core::StateReader& in) {
    s.restore(in);
    if (damping) damping_energy_ = in.real("damping_energy");
}

std::vector<core::StateOwner*> MechanicsStage::owners() {
    std::vector<core::StateOwner*> out{this};
    if (beams) out.push_back(beams.get());
    out.push_back(contacts.get()); // after the beams: its list skips the bonded pairs
    out.push_back(&*watch);
    out.push_back(&*escape);
    return out;
}

void MechanicsStage::add_measures(nlohmann::json& m) const {
    m["escaped_elements"] = escape->count();
    m["escaped_kinetic_energy_J"] = escape->energy();
    m["contact_energy_at_start_J"] = watch->stored_at_start() - beam_energy0_;
    if (strained_) m["beam_energy_at_start_J"] = beam_energy0_;
    m["dt_s"] = dt;
    m["dt_critical_estimate_s"] = crit.dt;
    m["steps_planned"] = n_steps;
    m["micro_density_kg_m3"] = rho_mu;
    m["load_N"] = total_load;
    m["contact_rebuilds"] = contacts->rebuilds();
    if (damping) m["damping_energy_J"] = damping_energy_;
    if (rest_tolerance_ > 0) {
        m["at_rest"] = at_rest();
        m["rest_residual"] = residual_;
    }
}

} // namespace abrade::coupling
