#include "core/case_keys.hpp"

#include "core/case_key_table.hpp"

#include <algorithm>
#include <sstream>

namespace abrade::core {

namespace {
constexpr double kBig = kBigKey;

std::vector<KeySpec> make_keys() {
    using T = KeyType;
    KeyTable t;
    auto add = [&t](std::string path, T type, std::string unit, std::string def,
                    std::string doc) -> KeySpec& {
        return t.add(std::move(path), type, std::move(unit), std::move(def), std::move(doc));
    };

    // [case]
    add("case.name", T::String, "-", "\"unnamed\"", "Name of the case, copied into summary.json.");
    add("case.description", T::String, "-", "\"\"", "Free text describing the case.");

    // [body]: shape and packing
    add("body.shape", T::String, "-", "\"half_sphere\"",
        "Shape of the body; every shape rests on the workpiece plane z = 0, flat top up.")
        .choices = {"box", "cap", "cylinder", "disk", "half_sphere", "sphere"};
    positive(add("body.diameter", T::Real, "m", "300e-6",
                 "Diameter of the sphere (sphere, half_sphere, cap), cylinder or disk."));
    positive(add("body.cap_height", T::Real, "m", "",
                 "cap: height of the cut above the lowest point (or give body.top_radius)."));
    positive(add("body.top_radius", T::Real, "m", "",
                 "cap: radius of the flat top, the pressure surface (gives the cut height)."));
    positive(add("body.size", T::RealList, "m", "[100e-6, 100e-6, 100e-6]",
                 "box: edge lengths [x, y, z]."));
    positive(add("body.length", T::Real, "m", "100e-6",
                 "cylinder: length along z; disk (axis along y, standing on its rim): thickness."));
    positive(add("body.element_radius", T::Real, "m", "",
                 "Mean element radius (give this or body.element_count)."));
    range(add("body.element_count", T::Integer, "-", "",
              "Target element count; the mean radius follows from it and is reported."),
          1, 5e7);
    auto& dispersion = add("body.dispersion", T::Real, "-", "0.25",
                           "Radii are uniform within +-dispersion of the mean (relative).");
    range(dispersion, 0, 1);
    dispersion.max_exclusive = true;
    range(add("body.seed", T::Integer, "-", "1", "Seed of the packing; same seed, same body."), 0,
          9e18);
    range(add("body.packing_fraction", T::Real, "-", "0.64",
              "Nominal packing fraction the radii are drawn for (dense random packing)."),
          0.3, 0.74);
    range(add("body.bond_gap", T::Real, "-", "0.02",
              "Pairs closer than this gap (relative to their mean radius) get a beam."),
          0, 0.5);
    range(add("body.min_beams", T::Integer, "-", "0",
              "Floater elimination: an element with fewer beams than this (a rattler of the "
              "packing has none) is joined to its nearest neighbours, smallest gap first, by "
              "stress-free beams until it has this many, as a bonded-particle genesis "
              "eliminates floaters. 0 keeps the packing's bonds."),
          0, 12);
    range(add("body.max_iterations", T::Integer, "-", "30000",
              "Cap on the packing relaxation (FIRE) iterations."),
          1, 1e8);
    add("body.file", T::String, "-", "\"\"",
        "Body file (HDF5), relative to the case file: loaded if it holds this body, else packed "
        "and written there. Empty: pack every run.");

    // [sets]
    range(add("sets.contact_depth", T::Real, "m", "",
              "Elements whose lowest point is within this height of the plane z = 0 form "
              "contact_layer (default: half the mean radius)."),
          0, kBig);
    range(add("sets.pressure_depth", T::Real, "m", "",
              "Elements whose top is within this depth of the flat top form pressure_surface "
              "(default: half the mean radius)."),
          0, kBig);
    positive(add("sets.zone_height", T::Real, "m", "",
                 "Height of the plane splitting bottom_zone (below) from top_zone (above); "
                 "absent: no zones."));

    add_scene_keys(t);

    // [effects]
    add("effects.list", T::StringList, "-", "[]",
        "Effects the scene runs; nothing else is allocated or computed. Each effect, what it "
        "needs and excludes, and the keys it reads: `abrade effects` (docs/effects.md).");

    // [material]: macro properties, linear between the points
    add("material.temperatures", T::RealList, "degC", "[20.0, 200.0, 650.0]",
        "Temperatures of the property tables (strictly increasing; held outside).");
    positive(add("material.conductivity", T::RealList, "W/mK", "[37.0, 20.0, 9.0]",
                 "Thermal conductivity K at material.temperatures."));
    positive(add("material.heat_capacity", T::RealList, "J/kgK", "[780.0, 1046.0, 1225.0]",
                 "Specific heat capacity c_p at material.temperatures."));
    positive(add("material.youngs_modulus", T::RealList, "Pa", "[385e9, 370e9, 343e9]",
                 "Macro Young's modulus at material.temperatures (temperature_stiffness)."));
    range(add("material.poisson", T::Real, "-", "0.22",
              "Macro Poisson's ratio of the grain (the Hertz figure of a settled grain)."),
          0.0, 0.5);
    add("material.expansion_temperatures", T::RealList, "degC",
        "[20.0, 500.0, 1000.0, 1200.0, 1400.0, 1500.0]",
        "Temperatures of the secant expansion table (effect thermal_expansion).");
    add("material.expansion_coefficients", T::RealList, "1/K",
        "[6.36e-6, 7.20e-6, 8.07e-6, 8.39e-6, 8.63e-6, 8.70e-6]",
        "Secant (mean) linear expansion coefficient from material.expansion_reference at "
        "each material.expansion_temperatures entry, linear between, held outside. "
        "Default: sintered 99.5 % alumina (Munro 1997, NIST SRD 150), from its density "
        "over temperature, ((rho(20 C) / rho(T))^(1/3) - 1) / (T - 20 C), at 500-1,500 C; "
        "at 20 C, where the density cannot give a secant, extended linearly from the 500 "
        "and 1,000 C values (docs/validation.md).");
    add("material.expansion_reference", T::Real, "degC", "20.0",
        "The temperature at which the packed body is free of thermal strain.");
    add("material.melting_temperature", T::Real, "degC", "2072.0",
        "Alumina's melting point (effect melting; without it, a peak above it is warned "
        "of on stderr and in summary.json's warnings).");
    positive(add("material.density", T::Real, "kg/m3", "3900.0",
                 "Real density (heat capacity); never the micro density of mass scaling."));

    // [thermal]
    add("thermal.initial_temperature", T::Real, "degC", "20.0", "Initial temperature.");
    positive(add("thermal.radius_ratio", T::Real, "-", "0.9430",
                 "Thermal radius ratio r_th: A_th = pi (r_th (R_i + R_j)/2)^2. Default: "
                 "calibrated by the virtual conduction test (README)."));
    range(add("thermal.flux", T::Real, "W/m2", "0.0", "Imposed flux density q_g."), 0, kBig);
    add("thermal.flux_region", T::String, "-", "\"strip\"",
        "strip: |x| <= flux_half_length across the whole body (the paper's 2D contact); "
        "patch: x^2 + y^2 <= flux_radius^2.")
        .choices = {"patch", "strip"};
    positive(add("thermal.flux_half_length", T::Real, "m", "17.5e-6",
                 "strip: half the contact length (the paper's is 35 um)."));
    positive(add("thermal.flux_radius", T::Real, "m", "17.5e-6", "patch: its radius."));
    add("thermal.flux_part", T::String, "-", "\"\"",
        "Boundary part that receives the flux; empty: the part touching the workpiece.");
    range(add("thermal.convection_h", T::Real, "W/m2K", "1e4",
              "Convection coefficient on the convective parts."),
          0, kBig);
    add("thermal.ambient_temperature", T::Real, "degC", "20.0", "Ambient temperature.");
    add("thermal.fixed_sets", T::StringList, "-", "[]",
        "Sets whose elements are held at thermal.initial_temperature (a heat sink), e.g. "
        "[\"pressure_surface\"] for the wheel side.");
    add("thermal.convective_parts", T::StringList, "-", "[]",
        "Boundary parts that convect; empty: the curved parts (sphere, rim, side).");
    range(add("thermal.contact_flux", T::Real, "W/m2", "384.3e6",
              "contact_flux: flux density over each touching element's pi R^2."),
          0, kBig);
    range(add("thermal.heat_partition", T::Real, "-", "0.48",
              "friction_heating: R_w, the share of the friction power that goes to the "
              "workpiece."),
          0, 1);
    add("thermal.solver", T::String, "-", "\"cvode\"",
        "Time integrator of the temperatures: cvode (BDF, variable step, rtol/atol) or "
        "explicit (forward Euler on each element's enthalpy at thermal.explicit_fraction of "
        "its stability limit, the heat's books closed to round-off; docs/study.md: what "
        "each costs).")
        .choices = {"cvode", "explicit"};
    range(add("thermal.explicit_fraction", T::Real, "-", "0.9",
              "explicit: the step as a fraction of forward Euler's stability limit (taken "
              "anew every coupling interval); each interval takes equal steps no longer."),
          1e-6, 1);
    add("thermal.linear_solver", T::String, "-", "\"spgmr\"",
        "CVODE's linear solver: spgmr (Krylov, Jacobi preconditioner, matrix-free) or klu "
        "(sparse direct on the assembled Jacobian). README, Heat: which is faster where.")
        .choices = {"klu", "spgmr"};
    positive(add("thermal.rtol", T::Real, "-", "1e-5", "CVODE relative tolerance."));
    positive(add("thermal.atol", T::Real, "K", "1e-3", "CVODE absolute tolerance."));
    range(add("thermal.max_steps", T::Integer, "-", "500000",
              "Most CVODE steps to one output or coupling time; more stops the run (exit 3)."),
          1, 1e12);

    // [micro]: cohesive beams and mass scaling
    positive(add("micro.radius_ratio", T::Real, "-", "0.445", "r_mu: beam radius / mean radius."));
    range(add("micro.poisson", T::Real, "-", "0.3", "nu_mu of the beams."), 0, 0.5);
    positive(add("micro.youngs_modulus", T::Real, "Pa", "4015e9",
                 "E_mu at room temperature (the top zone in two-zone mode)."));
    positive(add("micro.youngs_modulus_hot", T::Real, "Pa", "3575e9",
                 "two_zone: E_mu of the bottom zone (650 C)."));
    positive(add("micro.failure_stress", T::Real, "Pa", "1e9", "sigma_f_mu."));
    add("micro.failure_set", T::String, "-", "\"\"",
        "failure: the set whose beams may break (both ends in it); empty: every beam. The "
        "others keep an infinite strength at any temperature (e.g. the layers next to a "
        "loaded cut, which stand for the rest of the grain).");
    positive(add("micro.failure_constant", T::Real, "-", "1.0",
                 "C: beams break when sigma_vm > C sigma_f_mu (WFA 1, SG 2.2)."));
    add("micro.failure_criterion", T::String, "-", "\"von_mises\"",
        "failure: what a beam's stress is compared with its strength by: von_mises (the "
        "paper's, sigma_vm = sqrt(sigma^2 + 3 tau^2), tension and compression alike) or "
        "coulomb_mohr (brittle: at both extreme fibres, sigma_1 - sigma_3 / m against the "
        "strength, which is then the tensile one; m = micro.compressive_ratio) or "
        "axial_coulomb_mohr (the same on the section as a whole: s = N / A, tau = |V| / A + "
        "|M_t| r_b / J, bending left out) or element_stress (the same envelope on the "
        "principal stresses of the continuum at the beam: the mean of its two elements' "
        "virial stresses, (1 / V_e) sum 1/2 sym(-F (x) d) over each one's beams).")
        .choices = {"axial_coulomb_mohr", "coulomb_mohr", "element_stress", "von_mises"};
    range(add("micro.compressive_ratio", T::Real, "-", "10.0",
              "coulomb_mohr, axial_coulomb_mohr, element_stress: m, the compressive over "
              "tensile strength (alumina about 10)."),
          1.0, kBig);
    range(add("micro.stress_rings", T::Integer, "-", "1",
              "element_stress: how far an element's stress is averaged: 1, over it and its "
              "bonded neighbours; each more ring averages those means again (2 reaches the "
              "neighbours' neighbours, about three diameters). The lattice's local "
              "fluctuations (lateral tension under compression) shrink with the reach."),
          1, 8);
    add("micro.compressive_ratio_temperatures", T::RealList, "degC",
        "[20.0, 100.0, 200.0, 300.0, 400.0, 500.0, 750.0, 1000.0, 1100.0, 1200.0, 1300.0, "
        "1400.0, 1500.0]",
        "ductile_transition: temperatures of the m table (increasing).");
    auto& mr = add("micro.compressive_ratio_values", T::RealList, "-",
                   "[500.0, 267.0, 94.0, 50.0, 27.0, 16.0, 8.7, 4.4, 3.5, 2.6, 2.7, 2.8, 4.8]",
                   "ductile_transition: the element-stress criterion's m at those temperatures "
                   "(>= 1), at each beam's mean temperature, linear between points, held "
                   "outside. Default: dense alumina's compressive over flexural strength "
                   "(Munro 1997, NIST SRD 150: 7.9 at 20 C, 4.27 at 500 C, 2.03 at 1,000 C, "
                   "1.33 at 1,200 C) mapped to m by the bend and compression virtual tests "
                   "with micro.stress_rings = 2 (docs/validation.md); another reach needs "
                   "its own mapping.");
    range(mr, 1.0, kBig);
    add("micro.failure_stress_temperatures", T::RealList, "degC", "[20.0, 650.0]",
        "temperature_strength: temperatures of the sigma_f table (increasing).");
    auto& sf = add("micro.failure_stress_values", T::RealList, "Pa", "[1e9, 1e9]",
                   "temperature_strength: sigma_f at those temperatures; inf = unbreakable. "
                   "Linear between points, held outside; C still multiplies it.");
    positive(sf);
    sf.allow_infinite = true;
    add("micro.mass_scaling", T::String, "-", "\"total_mass\"",
        "How the elements' density is chosen: total_mass (the paper's: the body weighs "
        "micro.total_mass), wave (a compression wave, c = sqrt(E / rho_bulk) with E the "
        "first material.youngs_modulus, crosses the body's height in micro.wave_fraction of "
        "micro.contact_time) or none (material.density).")
        .choices = {"none", "total_mass", "wave"};
    positive(add("micro.total_mass", T::Real, "kg", "10.0",
                 "Mass scaling total_mass: the micro density makes the body weigh this much."));
    range(add("micro.wave_fraction", T::Real, "-", "0.02",
              "Mass scaling wave: the wave's transit over the contact time."),
          1e-6, 1);
    positive(add("micro.contact_time", T::Real, "s", "",
                 "Mass scaling wave: the contact time (default run.t_end)."));

    // [contact]
    positive(add("contact.stiffness", T::Real, "N/m", "1e6",
                 "kappa of every contact law (with failure, over ten times the beams' median axial "
                 "stiffness is warned of: a pair whose compressed beam breaks gains that much "
                 "energy)."));
    range(add("contact.restitution", T::Real, "-", "0.8", "Coefficient of restitution."), 0.01, 1);
    range(add("contact.friction", T::Real, "-", "0.7", "mu_mu, element on the workpiece."), 0, 10);
    range(add("contact.friction_third_body", T::Real, "-", "0.05",
              "Friction when a third-body element takes part."),
          0, 10);
    range(add("contact.friction_grain", T::Real, "-", "0.5",
              "Pair friction between grain elements no intact beam joins (a round value "
              "for self-mated dense alumina, dry; not fitted)."),
          0, 10);
    range(add("contact.tangential_stiffness_ratio", T::Real, "-", "0.285714",
              "Pair friction: k_t / kappa (2/7, LAMMPS's usual choice)."),
          1e-3, 10);
    add("contact.conduction_radius", T::String, "-", "\"overlap\"",
        "contact_conduction: the contact radius a of G = 2 K a. overlap: sqrt(R_eff delta), "
        "the DEM overlap's; hertz: the real contact's, (3 F R_eff / 4 E*)^(1/3) for the "
        "contact spring's force F = kappa delta, E* = E / 2 (1 - nu^2) from "
        "material.youngs_modulus at its first temperature and material.poisson (a DEM "
        "contact stiffness gives the wrong contact area for heat).")
        .choices = {"hertz", "overlap"};
    range(add("contact.adhesion", T::Real, "-", "1e-3",
              "gamma: third body with grain and with third body (F = gamma kappa R_eff)."),
          0, 1);
    range(add("contact.adhesion_workpiece", T::Real, "-", "1e-4",
              "gamma: third body with the workpiece."),
          0, 1);
    positive(add("contact.adhesion_range", T::Real, "-", "0.05",
                 "Adhesion acts while the gap is below this times R_eff."));

    // [load], [workpiece]
    positive(add("load.pressure", T::Real, "Pa", "105e6", "p_r on the pressure surface."));
    positive(add("load.pressure_radius", T::Real, "m", "",
                 "R_ps: F = p_r pi R_ps^2 (default: the radius of the body's flat top)."));
    add("load.share", T::String, "-", "\"equal\"",
        "How F is shared over the pressure surface: equal (the paper's uniform pressure) or "
        "boussinesq (each element R_i^2 z^3 / rho^5 from the body's lowest point: the "
        "traction a point contact passes across a cut of a larger grain).")
        .choices = {"boussinesq", "equal"};
    positive(add("load.descent_speed", T::Real, "m/s", "1.0",
                 "servo_descent: how fast the grain comes down when nothing holds it (the "
                 "servo's speed under the whole load)."));
    positive(add("load.descent_time", T::Real, "s", "",
                 "servo_descent: the time the descent takes to follow the grain's force "
                 "balance (default a tenth of the wave transit, wave_transit_s)."));
    positive(add("workpiece.speed", T::Real, "m/s", "30.0",
                 "Sliding speed s (friction power, friction_heating)."));
    positive(add("workpiece.youngs_modulus", T::Real, "Pa", "210e9",
                 "The workpiece's Young's modulus (hardened steel), for the Hertz figure of a "
                 "settled grain."));
    range(add("workpiece.poisson", T::Real, "-", "0.3",
              "The workpiece's Poisson's ratio, for the Hertz figure."),
          0.0, 0.5);
    add("workpiece.melting_temperature", T::Real, "degC", "1421.0",
        "The workpiece's melting point, above which the interface cannot run (effect "
        "interface_limit). Default: AISI D2 tool steel, the paper's tribometer pin, "
        "1,421 C (AZoM's D2 data sheet).");
    add("workpiece.sliding_direction", T::RealList, "-", "[1.0, 0.0, 0.0]",
        "Direction the workpiece slides in, [x, y, 0] in its plane z = 0 (normalised); "
        "friction acts along it.");

    // [calibration]: targets of `abrade calibrate`
    positive(add("calibration.youngs_modulus", T::Real, "Pa", "385e9",
                 "Target macro Young's modulus of the virtual tensile test."));
    range(add("calibration.poisson", T::Real, "-", "0.22", "Target macro Poisson's ratio."), 0,
          0.5);
    positive(
        add("calibration.tolerance", T::Real, "-", "0.005", "Relative tolerance on both targets."));
    add("calibration.test", T::String, "-", "\"\"",
        "What `abrade calibrate` runs: empty, the built-in tensile test on the case's body; "
        "tensile, this case (a tensile scene, e.g. cases/verification/tensile.toml) for each "
        "trial of r_mu and E_mu; conduction, this case (a conduction bar, e.g. "
        "cases/verification/heat_bar.toml) to find thermal.radius_ratio; strength, this case (a "
        "test to failure, e.g. cases/verification/strength_bend.toml) to find "
        "micro.failure_stress.")
        .choices = {"", "conduction", "strength", "tensile"};
    add("calibration.platen", T::String, "-", "\"top\"",
        "tensile: the measure of the pulled platen's force; stress = -force_z_sum / section. "
        "strength: the measure of the loading platen's force, whose largest |force_z_sum| "
        "is the peak.");
    add("calibration.strength_temperatures", T::RealList, "degC", "[20.0, 500.0, 1000.0, 1200.0]",
        "strength: temperatures of the target macro strength table (increasing); the "
        "calibration runs the case as written at the first, a check at the last.");
    positive(add("calibration.strength_values", T::RealList, "Pa", "[380e6, 375e6, 345e6, 300e6]",
                 "strength: target macro strength at those temperatures, the peak platen force "
                 "times calibration.stress_per_newton (default: the flexural strength of "
                 "sintered 99.5 % alumina, Munro 1997, NIST SRD 150, for a three-point bend)."));
    positive(add("calibration.stress_per_newton", T::Real, "1/m2", "",
                 "strength: what turns the platen's force into the test's stress: 1 / section "
                 "in tension or compression, 3 S / (2 b h^2) in a three-point bend."));
    auto& seeds = add("calibration.seeds", T::RealList, "-", "[]",
                      "strength: packings (body.seed) whose mean strength is calibrated; empty: "
                      "the case's own.");
    seeds.min = 0;
    add("calibration.gauge", T::String, "-", "\"middle\"",
        "tensile: the measure of the gauge's strain; E = stress / strain_zz, nu = "
        "-(strain_xx + strain_yy) / 2 strain_zz.");
    add("calibration.flow", T::String, "-", "\"cold_face\"",
        "conduction: the measure of the heat flow into the cold face (heat_flow).");
    add("calibration.gradient", T::String, "-", "\"middle\"",
        "conduction: the measure of the temperature gradient along z (temperature_gradient); "
        "K = flow / (section x -gradient).");
    positive(add("calibration.conductivity", T::Real, "W/mK", "37.0",
                 "conduction: target macro conductivity."));

    // [coupling]
    range(add("coupling.interval", T::Integer, "-", "10",
              "Mechanical steps per thermal interval; beam properties follow the new "
              "temperatures after each (one as long as the run is warned of: the two "
              "exchange only at its end)."),
          1, 1e9);

    // [run]
    range(add("run.t_end", T::Real, "s", "0.0", "Simulated time."), 0, kBig);
    positive(add("run.output_interval", T::Real, "s", "5e-5",
                 "Interval of series.csv rows, VTK steps and results.h5 outputs (a run "
                 "whose outputs would not fit on the disk is refused before it starts; one "
                 "below the time step is warned of: an output every step)."));
    positive(
        add("run.dt", T::Real, "s", "", "Mechanical time step (default: dt_factor x dt_crit)."));
    positive(add("run.dt_factor", T::Real, "-", "0.1",
                 "Mechanical step as a fraction of the critical-step estimate."));
    add("run.rotation", T::String, "-", "\"series\"",
        "How the drift turns each element's orientation: series (the half angle's Taylor "
        "series to sixth order, renormalised to first order, where every half angle of a "
        "block of four elements is under 0.02 rad, else exact) or exact (its sine and "
        "cosine, renormalised by a square root; the default before 2026-12-18). As "
        "accurate; other rounding; the series' step is 1.2-1.3x cheaper (docs/speed.md).")
        .choices = {"exact", "series"};
    add("run.threads", T::String, "-", "\"follow\"",
        "How many of the threads OMP_NUM_THREADS allows the parallel regions use: follow "
        "(all of them or one, whichever runs faster, timed in windows of 30 ms and tried "
        "again now and then: a core another process holds makes one thread the faster) or "
        "all (every step; for a dedicated machine). The same results either way, bit for "
        "bit; summary.json reports the steps on each count (docs/speed.md).")
        .choices = {"follow", "all"};
    range(add("run.rest_tolerance", T::Real, "-", "0.0",
              "Stop at rest: when the largest out-of-balance force on a free degree of "
              "freedom, over the mean reaction of the held elements and load of the loaded "
              "ones, falls below this (checked every run.rest_check_interval steps; needs a "
              "condition that holds or loads). 0: run to t_end."),
          0, 1);
    range(add("run.rest_check_interval", T::Integer, "-", "200",
              "Steps between the checks of run.rest_tolerance."),
          1, 1e9);
    add("run.stop_column", T::String, "-", "\"\"",
        "A series.csv column (e.g. a platen's top.force_z_sum) the run watches: it stops at "
        "the first output row where the column's magnitude has fallen below "
        "run.stop_below_peak times its largest so far, so a test to failure ends once the "
        "sample has broken. Empty: run to t_end.");
    range(add("run.stop_below_peak", T::Real, "-", "0.5",
              "The fraction of its peak under which run.stop_column stops the run."),
          0, 1);
    range(add("run.escape_distance", T::Real, "m", "0.0",
              "An element farther than this from the body's starting centre has flown off: it "
              "is frozen where it is and counted (escaped_elements). 0: ten body sizes."),
          0, kBig);

    // [output]
    add("output.vtk", T::Boolean, "-", "true", "Write vtk/elements.pvd and vtk/beams.pvd.");
    add("output.results_h5", T::Boolean, "-", "true",
        "Write results.h5 (every output step's fields, the series, SI units).");
    range(add("output.checkpoint_interval", T::Real, "s", "0.0",
              "Simulated time between checkpoints (checkpoint.h5, taken at the next coupling "
              "boundary). 0: only at the end and when SIGINT or SIGTERM stops the run."),
          0, kBig);

    std::vector<KeySpec> k = std::move(t.keys);
    std::sort(k.begin(), k.end(),
              [](const KeySpec& a, const KeySpec& b) { return a.path < b.path; });
    return k;
}
} // namespace

const std::vector<KeySpec>& case_keys() {
    static const std::vector<KeySpec> keys = make_keys();
    return keys;
}

namespace {
const KeySpec* find_exact(const std::string& path) {
    const auto& keys = case_keys();
    const auto it =
        std::lower_bound(keys.begin(), keys.end(), path,
                         [](const KeySpec& k, const std::string& p) { return k.path < p; });
    return it != keys.end() && it->path == path ? &*it : nullptr;
}
} // namespace

const KeySpec* find_key(const std::string& path) {
    if (const KeySpec* k = find_exact(path)) return k;
    return find_exact(wildcard_path(path));
}

std::string wildcard_path(const std::string& path) {
    // table.NAME.key -> table.*.key: the keys of named tables ([set.clamp], ...).
    const auto a = path.find('.'), b = path.rfind('.');
    if (a == std::string::npos || a == b) return path;
    return path.substr(0, a) + ".*" + path.substr(b);
}

std::string to_string(KeyType type) {
    switch (type) {
    case KeyType::Real:
        return "real";
    case KeyType::Integer:
        return "integer";
    case KeyType::Boolean:
        return "boolean";
    case KeyType::String:
        return "string";
    case KeyType::RealList:
        return "list of reals";
    case KeyType::StringList:
        return "list of strings";
    }
    return "?";
}

namespace {
std::string range_text(const KeySpec& k) {
    if (!k.choices.empty()) {
        std::string s = "one of";
        for (const auto& c : k.choices)
            s += " " + c;
        return s;
    }
    if (k.type == KeyType::Boolean || k.type == KeyType::String) return "";
    std::ostringstream os;
    const bool lo = k.min > -kBig, hi = k.max < kBig;
    if (lo) os << (k.min_exclusive ? "> " : ">= ") << k.min;
    if (lo && hi) os << ", ";
    if (hi) os << (k.max_exclusive ? "< " : "<= ") << k.max;
    return os.str();
}
} // namespace

std::string describe_keys(bool markdown) {
    std::ostringstream os;
    if (markdown) {
        os << "| key | type | unit | default | range | doc |\n|---|---|---|---|---|---|\n";
        for (const auto& k : case_keys())
            os << "| `" << k.path << "` | " << to_string(k.type) << " | " << k.unit << " | "
               << (k.default_value.empty() ? "none" : "`" + k.default_value + "`") << " | "
               << range_text(k) << " | " << k.doc << " |\n";
        return os.str();
    }
    for (const auto& k : case_keys()) {
        os << k.path << "  (" << to_string(k.type) << ", unit " << k.unit << ", default "
           << (k.default_value.empty() ? "none" : k.default_value);
        const std::string r = range_text(k);
        if (!r.empty()) os << ", " << r;
        os << ")\n    " << k.doc << "\n";
    }
    return os.str();
}

} // namespace abrade::core
