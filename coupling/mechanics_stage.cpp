#include "coupling/mechanics_stage.hpp"

#include "core/errors.hpp"
#include "core/stop_signal.hpp"
#include "mechanics/integrator.hpp"
#include "thermal/contact_radius.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>

namespace abrade::coupling {

using namespace mechanics;

namespace {
// The body's height (its elements' extent along z) and its bulk density over the
// element density (the packing fraction: element volumes over the shape's volume).
double height(const core::Body& body) {
    double lo = kInf, hi = -kInf;
    for (Index i = 0; i < body.elements.size(); ++i) {
        lo = std::min(lo, body.elements.position[i].z() - body.elements.radius[i]);
        hi = std::max(hi, body.elements.position[i].z() + body.elements.radius[i]);
    }
    return hi - lo;
}

double element_volume(const core::Body& body) {
    double volume = 0.0;
    for (Index i = 0; i < body.elements.size(); ++i)
        volume += body.elements.volume(i);
    return volume;
}

constexpr unsigned char kTranslations = FixX | FixY | FixZ;

double micro_density(const core::CaseFile& c, const core::Body& body) {
    const std::string mode = c.string("micro.mass_scaling");
    if (mode == "none") return c.real("material.density");
    const double volume = element_volume(body);
    if (mode == "total_mass") return c.real("micro.total_mass") / volume;
    // wave: c = H / (f t_c) and rho_bulk = E / c^2, rho_bulk = rho_mu x fraction.
    const double t_c = c.real_if("micro.contact_time").value_or(c.real("run.t_end"));
    const double speed = height(body) / (c.real("micro.wave_fraction") * t_c);
    const double bulk = c.reals("material.youngs_modulus").front() / (speed * speed);
    return bulk * body.shape.volume() / volume;
}
} // namespace

MechanicsStage::MechanicsStage(const core::CaseFile& c, const core::Body& body)
    : rho_mu(micro_density(c, body)) {
    const double bulk = rho_mu * element_volume(body) / body.shape.volume();
    wave_transit_s = height(body) / std::sqrt(c.reals("material.youngs_modulus").front() / bulk);
    mass_scaling_ = c.string("micro.mass_scaling");
    s = ElementState::at_rest(body.elements, rho_mu);
    const std::vector<double> e = c.reals("initial.strain");
    strained_ = e[0] != 0 || e[1] != 0 || e[2] != 0;
    if (strained_)
        for (Index i = 0; i < s.size(); ++i)
            s.x[i] += s.x[i].cwiseProduct(Vec3(e[0], e[1], e[2]));
    rest_tolerance_ = c.real("run.rest_tolerance");
    rotation_ = c.string("run.rotation") == "exact" ? mechanics::Rotation::Exact
                                                    : mechanics::Rotation::Series;
    rest_interval_ = c.integer("run.rest_check_interval");
    if (c.string("run.threads") == "follow" && omp_get_max_threads() > 1) {
        core::ThreadPilot::Settings ps;
        ps.most = omp_get_max_threads();
        // Test hook: change the count every this many steps, whatever the timings
        // (tests/cli/test_thread_determinism.cpp).
        if (const char* every = std::getenv("ABRADE_TEST_SWITCH_THREADS"))
            ps.switch_every = std::atol(every);
        pilot_.emplace(ps);
    }
    contact.stiffness = c.real("contact.stiffness");
    contact.restitution = c.real("contact.restitution");
    contact.friction = c.real("contact.friction");
    contact.friction_third = c.real("contact.friction_third_body");
    contact.adhesion = c.real("contact.adhesion");
    contact.adhesion_plane = c.real("contact.adhesion_workpiece");
    contact.adhesion_range = c.real("contact.adhesion_range");
    contact.friction_grain = c.real("contact.friction_grain");
    contact.tangential_ratio = c.real("contact.tangential_stiffness_ratio");
    laws = ContactLaws(contact);
    load.assign(body.elements.size(), Vec3::Zero());
}

void MechanicsStage::finish(const core::CaseFile& c, const core::Body& body) {
    contacts = std::make_unique<WearContacts>(body.elements.radius, laws);
    contacts->set_restore_beams(beams.get());
    crit = critical_time_step(s, beams.get(), contact.stiffness);
    if (damping) crit = with_viscous_damping(crit, damping->viscous);
    dt = c.real_if("run.dt").value_or(c.real("run.dt_factor") * crit.dt);
    if (dt > crit.dt)
        std::cerr << "abrade: warning: time step " << dt << " s is above the critical estimate "
                  << crit.dt << " s (element " << crit.element
                  << (damping && damping->viscous > 0 ? ", with damping.viscous" : "") << ")\n";
    contacts->set_time_step(dt);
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
        std::none_of(s.fixed.begin(), s.fixed.end(),
                     [](unsigned char f) { return f & kTranslations; }))
        c.fail("run.rest_tolerance",
               "rest is judged against the reactions and loads: no condition holds a "
               "translation or loads the body");
    if (const char* nan = std::getenv("ABRADE_TEST_INJECT_NAN")) inject_nan_step_ = std::atol(nan);
    // Test hook: every step by the general path (five regions), to compare the folded
    // one with (tests/cli/test_thread_determinism.cpp).
    if (const char* general = std::getenv("ABRADE_TEST_GENERAL_STEP"))
        general_step_ = std::string(general) == "1";
}

// Against the mean of what holds or loads an element: its reaction where held, its
// load where loaded.
double MechanicsStage::out_of_balance() const {
    double worst = 0.0, reaction = 0.0;
    long held = 0;
    for (Index i = 0; i < s.size(); ++i) {
        if (removed(s.fixed[i])) continue;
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
        if (s.fixed[i] & kTranslations) {
            reaction += r.norm();
            ++held;
        }
        worst = std::max(worst, free.norm());
    }
    return reaction > 0 ? worst / (reaction / static_cast<double>(held)) : kInf;
}

const std::vector<Index>& MechanicsStage::kernel_ranges() {
    // Refilled in place each call: no allocation in the step.
    if (beams)
        beams->element_ranges(ranges_);
    else
        contacts->element_ranges(ranges_);
    return ranges_;
}

const mechanics::Integrator& MechanicsStage::integrator() {
    if (!integrator_ || !integrator_->fits(s, dt))
        integrator_.emplace(s, IntegratorSettings{dt, 0.0, rotation_});
    return *integrator_;
}

void MechanicsStage::forces(const std::vector<unsigned char>& third, bool check_rest, bool loaded) {
    const Index n = s.size();
    if (!loaded) {
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            s.f[i] = load[i];
            s.torque[i].setZero();
        }
    }
    if (beams) beams->add_forces(s);
    contacts->add_forces(s, third, beams.get());
    if (check_rest) residual_ = out_of_balance();
    if (descent) {
        // A step's forces follow its descent_before, which found the members.
        if (!loaded) descent->update_members(s, third);
        descent->note_forces(s);
    }
    if (damping && descent) {
        // The grain's descent is the servo's: damp its motion about it.
        DampingFrame frame{Vec3::Zero(), &descent->members()};
        frame.velocity[descent->axis()] = descent->velocity();
        damping_energy_ -= dt * damping->apply(s, &frame);
    } else if (damping) {
        damping_energy_ -= dt * damping->apply(s);
    }
}

void MechanicsStage::descent_before(const std::vector<unsigned char>& third) {
    if (!descent) return;
    descent->update_members(s, third);
    descent->before_kick(s, dt);
}

// The servo's stiffness: the grain's contacts with the workpieces and with what it
// does not carry (third body, rattlers), each kappa (an upper bound along the axis),
// counted every tenth step (the pairs' count is a pass over the contact list).
void MechanicsStage::descent_after(long step) {
    if (!descent) return;
    if (step % 10 == 0) {
        const std::vector<unsigned char>& grain = descent->members();
        double n = 0.0;
        if (laws.plane) {
            const std::vector<double>& fn = contacts->plane_normal_force();
            for (Index i = 0; i < s.size(); ++i)
                if (fn[i] > 0 && grain[static_cast<size_t>(i)]) n += 1.0;
        }
        for (const WearContacts::Touch& c : contacts->touching_pairs(s, beams.get()))
            if (grain[static_cast<size_t>(c.i)] != grain[static_cast<size_t>(c.j)]) n += 1.0;
        descent_k_ = n * laws.normal.stiffness;
    }
    descent_power_ = descent->after_kick(s, dt, descent_k_);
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

MechanicsStage::Settled
MechanicsStage::settle(const std::vector<unsigned char>& third,
                       const std::function<void()>& tear_off,
                       const std::function<void(double, const std::string&)>& progress) {
    const auto t0 = std::chrono::steady_clock::now();
    const Settling& p = *settling;
    const std::vector<Vec3> full = load;
    Vec3 total = Vec3::Zero();
    for (const Vec3& f : full)
        total += f;
    const double magnitude = total.norm();
    std::optional<Damping> kept = std::move(damping);
    const double kept_energy = damping_energy_;
    damping = Damping{p.damping, 0.0, {}, {}};
    for (Index i = 0; i < s.size(); ++i)
        damping->set.push_back(i);
    contacts->set_friction(false);
    const Integrator& verlet = integrator();
    // The energy watch's tests through the settling too, every step as in the run (a
    // step above the critical one blows up here first), on a copy: the run's books
    // start after it.
    mechanics::EnergyWatch guard = *watch;
    Settled r;
    for (long k = 1;; ++k) {
        const double t = static_cast<double>(k) * dt;
        const double ramp = std::min(1.0, t / p.ramp_time);
        for (Index i = 0; i < s.size(); ++i)
            load[i] = ramp * full[i];
        if (beams && !general_step_) {
            folded_step(verlet, third); // its damping set holds every element, sorted
        } else {
            descent_before(third);
            verlet.kick_drift(s, &load, &kernel_ranges());
            forces(third, false, true);
            verlet.kick(s, &kernel_ranges());
        }
        descent_after(k);
        try {
            guard.check(k, t, k % 10 == 0, s, load, beams.get(), power_in());
            // The deepest overlap at each check (the run's watch keeps the largest).
            if (k % p.check_interval == 0) {
                const WearContacts::Stored st = contacts->stored(s, beams.get());
                watch->note_depth(st.depth, st.i, st.j, k, t);
            }
        } catch (const NumericalError& e) {
            throw NumericalError(std::string("settling: ") + e.what());
        }
        if (tear_off) tear_off();
        if (pilot_) pilot_->tick();
        if (k % p.check_interval != 0) continue;
        // The workpieces' reaction against the load.
        Vec3 reaction = Vec3::Zero();
        const std::vector<double> each = contacts->plane_forces(s);
        for (size_t w = 0; w < each.size(); ++w)
            reaction += each[w] * laws.plane->planes[w].normal;
        r = {k, t, 0.0, -reaction.dot(total) / (magnitude * magnitude),
             (total + reaction).norm() / magnitude};
        // A stiff scene settles for hours: a stop signal must not wait for it.
        if (const int sig = core::stop_requested())
            throw core::StoppedBeforeRun(sig, "settling",
                                         "the run had not started, so there is no checkpoint");
        if (progress) {
            std::ostringstream os;
            os.precision(3);
            os << "t = " << t * 1e6 << " us, " << k << " steps, workpiece " << 100 * r.share
               << " % of the load";
            progress(std::min(1.0, t / p.max_time), os.str());
        }
        if (t >= p.ramp_time && r.residual < p.tolerance && r.share >= p.share) break;
        if (t > p.max_time) {
            std::ostringstream os;
            os << "settling: not at rest after " << t << " s (" << k << " steps): the workpieces "
               << "carry " << 100 * r.share << " % of the load, residual " << r.residual
               << " (settle.tolerance " << p.tolerance << ", settle.share " << p.share << ")";
            throw NumericalError(os.str());
        }
    }
    for (Index i = 0; i < s.size(); ++i) {
        s.v[i].setZero();
        s.w[i].setZero();
    }
    damping = std::move(kept);
    damping_energy_ = kept_energy;
    contacts->set_friction(true);
    if (beams && !p.failure) beams->forget_overloads();
    load = full;
    forces(third); // at rest, with friction: what the first step starts from
    // The settled beams' energy is the start's, apart from the contacts' (so a later
    // change of the beams at the start, beams_changed_at_start, replaces it).
    beam_energy0_ = beams ? beams->strain_energy(s) : 0.0;
    watch->set_stored_at_start(contacts->elastic_energy(s, beams.get()) + beam_energy0_);
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double mass = 0.0;
    for (const double mi : s.mass)
        mass += mi;
    const double touching = static_cast<double>(std::max<Index>(contacts->touching(), 1));
    r.contact_period = 2 * kPi * std::sqrt(mass / (touching * contact.stiffness));
    r.contact_radius = std::sqrt(contacts->touching_area() / kPi);
    r.touching = static_cast<long>(contacts->touching());
    // The real area, as Kratos ThermalDEM's real-contact models map a DEM contact to
    // Hertz's: each touching element a sphere of its own radius on the steel.
    r.real_contact_radius =
        thermal::real_patch_radius(contacts->plane_normal_force(), contacts->radii(), p.e_star);
    settled_ = r;
    return r;
}

void MechanicsStage::beams_changed_at_start() {
    if (!beams) return;
    const double e = beams->strain_energy(s);
    watch->set_stored_at_start(watch->stored_at_start() - beam_energy0_ + e);
    beam_energy0_ = e;
}

std::vector<double> MechanicsStage::take_friction_work() {
    std::vector<double> out(friction_work_.size(), 0.0);
    out.swap(friction_work_);
    return out;
}

double MechanicsStage::take_workpiece_force() {
    const double f =
        workpiece_window_time_ > 0 ? workpiece_window_impulse_ / workpiece_window_time_ : 0.0;
    workpiece_impulse_ += workpiece_window_impulse_;
    workpiece_time_ += workpiece_window_time_;
    workpiece_window_impulse_ = workpiece_window_time_ = 0.0;
    return f;
}

void MechanicsStage::step(long step, double t, const std::vector<unsigned char>& third) {
    const Integrator& verlet = integrator();
    for (const PrescribedVelocity& v : velocities)
        v.apply(s, t - 0.5 * dt);
    update_load(t);
    const bool check_rest = rest_tolerance_ > 0 && step % rest_interval_ == 0;
    if (!beams && !descent && !damping && !check_rest && !s.oriented() &&
        step != inject_nan_step_) {
        // Contacts alone: the kick and drift, the forces and the second kick in the
        // contact kernel's one parallel region, each thread on its own elements (one
        // region a step instead of three; the same operations, the same bits).
        const WearContacts::RangeWork work{
            [&](Index from, Index to) { verlet.kick_drift_range(s, &load, from, to); },
            [&](Index from, Index to) { verlet.kick_range(s, from, to); }};
        contacts->add_forces(s, third, nullptr, &work);
    } else if (beams && damping && !check_rest && step != inject_nan_step_ && !general_step_ &&
               std::is_sorted(damping->set.begin(), damping->set.end())) {
        folded_step(verlet, third);
    } else {
        descent_before(third);
        verlet.kick_drift(s, &load, &kernel_ranges());
        forces(third, check_rest, true);
        if (step == inject_nan_step_)
            s.f[s.size() / 2].x() = std::numeric_limits<double>::quiet_NaN();
        verlet.kick(s, &kernel_ranges());
    }
    descent_after(step);
    if (settled_) {
        double f = 0.0;
        for (const double fi : contacts->plane_normal_force())
            f += fi;
        workpiece_window_impulse_ += f * dt;
        workpiece_window_time_ += dt;
    }
    if (!friction_work_.empty()) {
        const std::vector<double>& p = contacts->plane_friction_power();
        for (Index i = 0; i < s.size(); ++i)
            if (p[i] > 0) {
                friction_work_[i] += p[i] * dt;
                friction_work_total_ += p[i] * dt;
            }
    }
}

void MechanicsStage::folded_step(const Integrator& verlet,
                                 const std::vector<unsigned char>& third) {
    descent_before(third);
    DampingFrame frame{Vec3::Zero(), descent ? &descent->members() : nullptr};
    if (descent) {
        frame.velocity[descent->axis()] = descent->velocity();
        along_axis_.resize(static_cast<size_t>(s.size()));
    }
    damping->prepare();
    // Each thread's kick and drift, a barrier, the beams' slots, the contacts, and each
    // thread's damping and second kick right after its elements' last contact term:
    // one region and two barriers a step, where the general step has five regions.
    beams->begin_forces();
    const WearContacts::RangeWork work{
        [&](Index from, Index to) { verlet.kick_drift_part(s, &load, from, to); },
        [&](Index from, Index to) {
            if (descent)
                for (Index i = from; i < to; ++i)
                    along_axis_[static_cast<size_t>(i)] = s.f[i][descent->axis()];
            damping->apply_range(s, descent ? &frame : nullptr, from, to);
            verlet.kick_range(s, from, to);
        },
        [&](int slot) { beams->slot_forces(s, slot); }, s.oriented() ? 4 : 1};
    contacts->add_forces(s, third, beams.get(), &work);
    beams->end_forces(s);
    if (descent) descent->note_forces(along_axis_);
    damping_energy_ -= dt * damping->power();
}

double MechanicsStage::power_in() const {
    double moving = 0.0; // what the prescribed velocities put in
    for (const PrescribedVelocity& v : velocities)
        moving += v.power(s);
    if (descent) moving += descent_power_;
    return moving;
}

void MechanicsStage::after_step(long step, double t, const std::vector<unsigned char>& third) {
    const bool energy = step % 10 == 0 || step == n_steps;
    const double strain = watch->check(step, t, energy, s, load, beams.get(), power_in());
    // The contacts' stored energy and deepest overlap: with a plane at every energy
    // check (the grain's ratio below needs the energy), else every hundredth step.
    WearContacts::Stored stored;
    if (energy && (laws.plane || (laws.pairs && step % 100 == 0))) {
        stored = contacts->stored(s, beams.get());
        watch->note_depth(stored.depth, stored.i, stored.j, step, t);
    }
    // A grain on a workpiece: its own motion apart from the third body's.
    if (energy && laws.plane) {
        double grain = 0.0, torn = 0.0, mass = 0.0;
        Vec3 momentum = Vec3::Zero();
        for (Index i = 0; i < s.size(); ++i) {
            const double k =
                0.5 * s.mass[i] * s.v[i].squaredNorm() + 0.5 * s.inertia[i] * s.w[i].squaredNorm();
            if (!third.empty() && third[i]) {
                torn += k;
            } else {
                grain += k;
                momentum += s.mass[i] * s.v[i];
                mass += s.mass[i];
            }
        }
        double rigid = mass > 0 ? 0.5 * momentum.squaredNorm() / mass : 0.0;
        if (descent && mass > 0) {
            // The descent has the servo's mass, not the scaled one.
            const double p = momentum[descent->axis()];
            const double along = (descent->mass() / mass - 1.0) * 0.5 * p * p / mass;
            grain += along;
            rigid += along;
        }
        watch->note_grain(grain, rigid, strain + stored.energy, torn);
    }
    escape->apply(s);
    if (pilot_) pilot_->tick();
}

void MechanicsStage::save(core::StateWriter& out) const {
    s.save(out);
    if (damping) out.real("damping_energy", damping_energy_);
    if (descent) {
        out.real("descent_velocity", descent->velocity());
        out.real("descent_drift", descent->drift());
        out.real("descent_stiffness", descent_k_);
        out.real("descent_fastest", descent->fastest());
    }
    if (!friction_work_.empty()) out.real("friction_work", friction_work_total_);
    if (settled_) {
        out.real("settle_steps", static_cast<double>(settled_->steps));
        out.real("settle_time", settled_->time);
        out.real("settle_wall_s", settled_->wall_s);
        out.real("settle_share", settled_->share);
        out.real("workpiece_impulse", workpiece_impulse_);
        out.real("workpiece_time", workpiece_time_);
        out.real("workpiece_window_impulse", workpiece_window_impulse_);
        out.real("workpiece_window_time", workpiece_window_time_);
        out.real("settle_residual", settled_->residual);
        out.real("settle_contact_period", settled_->contact_period);
        out.real("settle_contact_radius", settled_->contact_radius);
        out.real("settle_touching", static_cast<double>(settled_->touching));
        out.real("settle_real_contact_radius", settled_->real_contact_radius);
    }
}

void MechanicsStage::restore(const core::StateReader& in) {
    s.restore(in);
    if (damping) damping_energy_ = in.real("damping_energy");
    if (descent) {
        descent->restore(in.real("descent_velocity"), in.real("descent_drift"),
                         in.real("descent_fastest"));
        descent_k_ = in.real("descent_stiffness");
    }
    if (!friction_work_.empty()) friction_work_total_ = in.real("friction_work");
    if (settling)
        settled_ = Settled{static_cast<long>(in.real("settle_steps")),
                           in.real("settle_time"),
                           in.real("settle_wall_s"),
                           in.real("settle_share"),
                           in.real("settle_residual"),
                           in.real("settle_contact_period"),
                           in.real("settle_contact_radius"),
                           static_cast<long>(in.real("settle_touching")),
                           in.real("settle_real_contact_radius")};
    if (settling) {
        workpiece_impulse_ = in.real("workpiece_impulse");
        workpiece_time_ = in.real("workpiece_time");
        workpiece_window_impulse_ = in.real("workpiece_window_impulse");
        workpiece_window_time_ = in.real("workpiece_window_time");
    }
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
    if (laws.plane || laws.pairs) m["contact_depth_max"] = watch->contact_depth_max();
    m["contact_energy_at_start_J"] = watch->stored_at_start() - beam_energy0_;
    if (strained_ || beam_energy0_ > 0) m["beam_energy_at_start_J"] = beam_energy0_;
    m["dt_s"] = dt;
    m["threads_most"] = pilot_ ? pilot_->most() : omp_get_max_threads();
    if (pilot_) {
        m["thread_steps"] = pilot_->steps_on(); // on 1, 2, ... threads
        m["thread_switches"] = pilot_->switches();
        m["thread_tries"] = pilot_->tries();
    }
    m["dt_critical_estimate_s"] = crit.dt;
    m["steps_planned"] = n_steps;
    m["micro_density_kg_m3"] = rho_mu;
    m["mass_scaling"] = mass_scaling_;
    m["wave_transit_s"] = wave_transit_s;
    m["kinetic_to_elastic_max"] = watch->kinetic_to_elastic_max();
    if (laws.plane) {
        m["grain_kinetic_to_elastic_max"] = watch->grain_kinetic_to_elastic_max();
        m["grain_internal_kinetic_to_elastic_max"] = watch->grain_internal_kinetic_to_elastic_max();
        m["third_body_kinetic_max_J"] = watch->third_body_kinetic_max();
    }
    m["load_N"] = total_load;
    m["contact_rebuilds"] = contacts->rebuilds();
    if (damping) m["damping_energy_J"] = damping_energy_;
    if (descent) m["descent_fastest_m_s"] = descent->fastest();
    if (!friction_work_.empty()) m["friction_work_J"] = friction_work_total_;
    if (settled_) {
        m["settle_steps"] = settled_->steps;
        m["settle_time_s"] = settled_->time;
        m["settle_wall_s"] = settled_->wall_s;
        m["settle_workpiece_share"] = settled_->share;
        m["settle_residual"] = settled_->residual;
        m["settle_contact_period_s"] = settled_->contact_period;
        m["settle_contact_radius_um"] = 1e6 * settled_->contact_radius;
        m["settle_touching_elements"] = settled_->touching;
        m["settle_real_contact_radius_um"] = 1e6 * settled_->real_contact_radius;
        const double time = workpiece_time_ + workpiece_window_time_;
        // What the workpieces carried while sliding, on average: a descent that
        // lags the wear leaves part of the load unbalanced.
        if (time > 0 && total_load > 0)
            m["workpiece_force_over_load"] =
                (workpiece_impulse_ + workpiece_window_impulse_) / time / total_load;
        if (settling->hertz_radius > 0) {
            m["hertz_contact_radius_um"] = 1e6 * settling->hertz_radius;
            m["settle_contact_radius_over_hertz"] =
                settled_->contact_radius / settling->hertz_radius;
            m["settle_real_contact_radius_over_hertz"] =
                settled_->real_contact_radius / settling->hertz_radius;
        }
    }
    if (rest_tolerance_ > 0) {
        m["at_rest"] = at_rest();
        m["rest_residual"] = residual_;
    }
}

} // namespace abrade::coupling
