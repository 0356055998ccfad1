#pragma once
// The mechanical part of a scene: the elements' motion (velocity Verlet), the
// forces of the effects that ask for them (cohesive beams, contact laws, the load
// on the pressure surface), the energy watch and the escape guard. The effects'
// builders fill in beams, laws and load; finish() then makes the contacts and
// chooses the time step.
#include "core/body.hpp"
#include "core/case_file.hpp"
#include "core/state_io.hpp"
#include "core/thread_pilot.hpp"
#include "mechanics/cohesive_beams.hpp"
#include "mechanics/damping.hpp"
#include "mechanics/energy_watch.hpp"
#include "mechanics/escape_guard.hpp"
#include "mechanics/integrator.hpp"
#include "mechanics/servo_descent.hpp"
#include "mechanics/set_loads.hpp"
#include "mechanics/time_step.hpp"
#include "mechanics/wear_contacts.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>

namespace abrade::coupling {

class MechanicsStage final : public core::StateOwner {
  public:
    /// Elements at rest, with the micro density of mass scaling.
    MechanicsStage(const core::CaseFile& c, const core::Body& body);

    // What the effects build.
    std::unique_ptr<mechanics::CohesiveBeams> beams;
    mechanics::ContactParams contact;
    mechanics::ContactLaws laws;
    std::vector<Vec3> load; ///< N per element (the constant part, plus set forces now)
    double total_load = 0.0;
    std::vector<mechanics::PrescribedVelocity> velocities;
    std::vector<mechanics::SetForce> set_forces;
    /// Damping ([damping]); none when the case has none.
    std::optional<mechanics::Damping> damping;
    /// Effect servo_descent: the grain's mean motion along the load without inertia.
    std::optional<mechanics::ServoDescent> descent;
    /// Effect settling: the load comes on in a damped ramp, without friction (and
    /// without failure unless asked), until the workpieces carry it; then the
    /// velocities are zeroed and the contact's t = 0 begins.
    struct Settling {
        double ramp_time = 0.0, damping = 0.7, tolerance = 1e-3, share = 0.99, max_time = 0.0;
        bool failure = false;
        long check_interval = 100;
        /// Hertz's contact radius of the body's sphere on the workpiece under the load
        /// (real moduli), m; 0 when the body is not round.
        double hertz_radius = 0.0;
        /// The real moduli's contact modulus against the workpiece, 1 / E* = (1 -
        /// nu1^2) / E1 + (1 - nu2^2) / E2 (Pa).
        double e_star = 0.0;
    };
    std::optional<Settling> settling;
    struct Settled {
        long steps = 0;
        double time = 0.0, wall_s = 0.0;
        double share = 0.0;    ///< of the load the workpieces carry
        double residual = 0.0; ///< |load + workpieces' reaction| / |load|
        /// 2 pi sqrt(M / (n kappa)): the body bouncing on its n touching elements'
        /// contact springs, the slowest mode of a settled grain.
        double contact_period = 0.0;
        double contact_radius = 0.0; ///< sqrt(patch / pi), the patch touching_area()
        long touching = 0;           ///< elements touching the workpieces
        /// The real area's radius, sqrt(A_r / pi): each touching element's own Hertz
        /// contact on the workpiece, a_i = (3 F_i R_i / 4 E*)^(1/3) under its own
        /// normal force, A_r the sum of pi a_i^2 (m).
        double real_contact_radius = 0.0;
    };

    /// After the effects: contacts, critical and chosen time step, guards.
    void finish(const core::CaseFile& c, const core::Body& body);
    /// Before the first step: the contacts' elastic energy, the first forces.
    void start(const std::vector<unsigned char>& third);
    /// Effect settling, after start(): returns how it went; throws NumericalError when
    /// the body is not settled by settling->max_time. tear_off, when given, runs
    /// after every step (settle.failure).
    /// progress is told the fraction of settle.max_time gone and the load's share on
    /// the workpieces at each check; a stop signal there throws core::StoppedBeforeRun.
    Settled settle(const std::vector<unsigned char>& third, const std::function<void()>& tear_off,
                   const std::function<void(double, const std::string&)>& progress);
    /// After the start's temperatures set the beams (thermal_expansion: a body off its
    /// reference temperature starts with strained beams): their energy counts as held
    /// at the start.
    void beams_changed_at_start();
    /// Effect friction_heating: from now on every step adds the plane friction's work
    /// on each element (J) for take_friction_work.
    void track_friction_work() { friction_work_.assign(s.size(), 0.0); }
    /// The work since the last call, per element (and zeroes it).
    std::vector<double> take_friction_work();
    /// J the plane friction did over the whole run (with track_friction_work).
    double friction_work() const { return friction_work_total_; }
    /// A settled scene's mean normal force on the workpieces since the last call (N),
    /// over every element touching them (the third body's too); starts again.
    double take_workpiece_force();
    /// One step to time t: kick, drift, forces, kick.
    void step(long step, double t, const std::vector<unsigned char>& third);
    /// After the step and the coupling: energy watch (with the grain apart from the
    /// third body), escapes.
    void after_step(long step, double t, const std::vector<unsigned char>& third);
    /// W put in by other means than the loads this step: prescribed velocities and
    /// the servo's descent (the energy watch's other_power).
    double power_in() const;

    mechanics::ElementState s;
    std::unique_ptr<mechanics::WearContacts> contacts;
    std::optional<mechanics::EnergyWatch> watch;
    std::optional<mechanics::EscapeGuard> escape;
    double rho_mu = 0.0, dt = 0.0;
    double wave_transit_s = 0.0; ///< H / sqrt(E / rho_bulk), the body's height
    long n_steps = 0;
    mechanics::CriticalStep crit{};

    /// The owners of mechanical state, in restore order (this one holds the elements).
    std::vector<core::StateOwner*> owners();
    std::string state_group() const override { return "elements"; }
    void save(core::StateWriter& out) const override;
    void restore(const core::StateReader& in) override;
    /// dt, critical step, density, load, rebuilds, escapes, energy at the start.
    void add_measures(nlohmann::json& m) const;
    /// run.rest_tolerance: whether the last check found the scene at rest.
    bool at_rest() const { return rest_tolerance_ > 0 && residual_ < rest_tolerance_; }

  private:
    /// check_rest: measure the out-of-balance force before damping takes its share.
    /// loaded: the forces already hold the load and the torques zero (the
    /// integrator's drift set them), else they are set here.
    void forces(const std::vector<unsigned char>& third, bool check_rest = false,
                bool loaded = false);
    /// The integrator for dt and these masses (made again when dt changes).
    const mechanics::Integrator& integrator();
    std::optional<mechanics::Integrator> integrator_;
    /// The element split of the step's main force kernel (the beams', else the
    /// contacts'), which the integrator follows so each core updates the elements
    /// its caches hold (a fresh split every call: the kernels move theirs).
    const std::vector<Index>& kernel_ranges();
    std::vector<Index> ranges_;
    /// Largest force on a free degree of freedom over the mean reaction of the held
    /// elements and load of the loaded ones.
    double out_of_balance() const;
    double rest_tolerance_ = 0.0, residual_ = kInf;
    mechanics::Rotation rotation_ = mechanics::Rotation::Series; ///< run.rotation
    long rest_interval_ = 200;
    std::string mass_scaling_;
    /// run.threads = "follow": the thread count the steps use (none with one thread).
    std::optional<core::ThreadPilot> pilot_;
    std::optional<Settled> settled_;    ///< after settle(), for the summary and checkpoints
    std::vector<double> friction_work_; ///< J per element since the last take (if tracked)
    double friction_work_total_ = 0.0;
    /// N s on the workpieces since the settled start, and since the last take, and
    /// the time of each (a settled scene only).
    double workpiece_impulse_ = 0.0, workpiece_window_impulse_ = 0.0;
    double workpiece_time_ = 0.0, workpiece_window_time_ = 0.0;
    bool strained_ = false;     ///< initial.strain given
    double beam_energy0_ = 0.0; ///< J the start holds in its beams (strain, expansion)
    /// The set forces at time t on top of the constant load.
    void update_load(double t);
    std::vector<Vec3> constant_load_;
    double damping_energy_ = 0.0;    ///< J taken out by damping so far
    std::vector<double> along_axis_; ///< per element, its force along the servo's axis
    double descent_power_ = 0.0;     ///< W the servo put in over the last step
    /// A step of beams, contacts and damping (a sorted set), with the servo if there is
    /// one: the kick and drift, the beams, the contacts, the damping and the second
    /// kick in the contact kernel's one parallel region (each thread on its own
    /// elements, two barriers), the servo's force per element before the damping,
    /// summed after the region in element order. The same operations and bits as
    /// the general step (test Determinism.FoldedStepMatchesTheGeneralStep).
    void folded_step(const mechanics::Integrator& verlet, const std::vector<unsigned char>& third);
    /// servo_descent around a step's kicks (no-ops without it).
    void descent_before(const std::vector<unsigned char>& third);
    void descent_after(long step);
    double descent_k_ = 0.0;    ///< N/m, the servo's contact stiffness (every tenth step)
    long inject_nan_step_ = -1; ///< test hook ABRADE_TEST_INJECT_NAN=STEP
    bool general_step_ = false; ///< test hook ABRADE_TEST_GENERAL_STEP=1
};

} // namespace abrade::coupling
