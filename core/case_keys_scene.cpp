// The keys of a scene's named tables and scene-wide settings: sets, conditions,
// damping, measures (see core/case_key_table.hpp).
#include "core/case_key_table.hpp"

namespace abrade::core {

void add_scene_keys(KeyTable& t) {
    using T = KeyType;
    constexpr double kBig = kBigKey;
    auto add = [&t](std::string path, T type, std::string unit, std::string def,
                    std::string doc) -> KeySpec& {
        return t.add(std::move(path), type, std::move(unit), std::move(def), std::move(doc));
    };

    // [set.NAME]: sets of elements by region, or combined from other sets
    add("set.*.region", T::String, "-", "\"\"",
        "all, box (min, max), sphere (centre, radius), cylinder (centre, axis, radius), "
        "half_space ((x - point) . normal >= 0), boundary (within distance of a boundary part), "
        "ids (a file of element indices); empty: a combination (union, intersection, "
        "difference). Element centres, as packed.")
        .choices = {"", "all", "box", "boundary", "cylinder", "half_space", "ids", "sphere"};
    add("set.*.min", T::RealList, "m", "", "box: lowest corner [x, y, z].");
    add("set.*.max", T::RealList, "m", "", "box: highest corner [x, y, z].");
    add("set.*.centre", T::RealList, "m", "", "sphere, cylinder: centre [x, y, z].");
    positive(add("set.*.radius", T::Real, "m", "", "sphere, cylinder: radius."));
    add("set.*.axis", T::RealList, "-", "[0.0, 0.0, 1.0]", "cylinder: axis direction.");
    add("set.*.point", T::RealList, "m", "", "half_space: a point of the plane.");
    add("set.*.normal", T::RealList, "-", "", "half_space: the normal pointing into the set.");
    add("set.*.part", T::String, "-", "\"\"", "boundary: the shape's boundary part.");
    range(add("set.*.distance", T::Real, "m", "",
              "boundary: elements whose surface is within this of the part (default half the "
              "mean radius)."),
          0, kBig);
    add("set.*.file", T::String, "-", "\"\"",
        "ids: file of element indices (whitespace separated), relative to the case file.");
    add("set.*.union", T::StringList, "-", "[]", "Elements in any of these sets.");
    add("set.*.intersection", T::StringList, "-", "[]", "Elements in all of these sets.");
    add("set.*.difference", T::StringList, "-", "[]",
        "Elements of the first set that are in none of the others.");
    add("set.*.allow_empty", T::Boolean, "-", "false", "Accept an empty set (else exit 2).");

    // [condition.NAME]: boundary conditions and loads on a set
    add("condition.*.type", T::String, "-", "",
        "What the condition does: one of the registry's condition effects (`abrade effects`, "
        "docs/effects.md), which also lists the keys each reads.");
    add("condition.*.set", T::String, "-", "", "The set it acts on.");
    add("condition.*.axes", T::StringList, "-", "[]",
        "fix: translations held; velocity: translations driven (empty: all three).")
        .choices = {"x", "y", "z"};
    add("condition.*.rotation", T::Boolean, "-", "false", "fix: rotation held.");
    add("condition.*.velocity", T::RealList, "m/s", "",
        "velocity: [vx, vy, vz] every element of the set moves with (those axes held), "
        "times the ramp.");
    add("condition.*.force", T::RealList, "N", "",
        "force: total [Fx, Fy, Fz] on the set, times the ramp.");
    add("condition.*.share", T::String, "-", "\"equal\"",
        "force, heat_flux, set_convection: share over the set's elements equally or by area "
        "(R_i^2).")
        .choices = {"area", "equal"};
    add("condition.*.ramp_times", T::RealList, "s", "[]",
        "Times of a piecewise-linear factor on the value (strictly increasing; held after "
        "the last). Empty: constant.");
    add("condition.*.ramp_factors", T::RealList, "-", "[]", "The factor at ramp_times.");
    add("condition.*.temperature", T::Real, "degC", "", "temperature: held at this value.");
    range(add("condition.*.flux", T::Real, "W/m2", "", "heat_flux: flux density."), -kBig, kBig);
    positive(add("condition.*.area", T::Real, "m2", "",
                 "heat_flux, set_convection: the surface the set stands for."));
    range(add("condition.*.h", T::Real, "W/m2K", "", "set_convection: coefficient."), 0, kBig);
    add("condition.*.ambient", T::Real, "degC", "20.0", "set_convection: ambient temperature.");

    // [damping]
    range(add("damping.local", T::Real, "-", "0.0",
              "Cundall's local damping: each force and torque component is reduced by this "
              "times its magnitude against the velocity. 0: off."),
          0, 1);
    range(add("damping.viscous", T::Real, "1/s", "0.0",
              "Viscous damping: a force -beta m v on each element. 0: off."),
          0, kBig);
    add("damping.set", T::String, "-", "\"\"", "The damped set; empty: every element.");

    // [plane.NAME]: workpieces; without any, the paper's plane z = 0 ([workpiece])
    add("plane.*.point", T::RealList, "m", "[0.0, 0.0, 0.0]", "A point of the plane.");
    add("plane.*.normal", T::RealList, "-", "[0.0, 0.0, 1.0]",
        "The plane's normal, pointing towards the body (normalised).");
    add("plane.*.sliding_direction", T::RealList, "-", "[1.0, 0.0, 0.0]",
        "Direction the plane slides in, in the plane (normalised); friction acts along it "
        "(a plane at rest is frictionless).");
    range(add("plane.*.speed", T::Real, "m/s", "0.0",
              "Sliding speed (friction_heating's power with one plane)."),
          0, kBig);
    range(add("plane.*.friction", T::Real, "-", "",
              "mu of elements against this plane (effect friction); default contact.friction."),
          0, 10);

    // [settle]: effect settling
    positive(add("settle.ramp_time", T::Real, "s", "",
                 "The load rises linearly over this time (default ten wave transits, "
                 "wave_transit_s in summary.json)."));
    range(add("settle.damping", T::Real, "-", "0.7",
              "Local (Cundall) damping on every element while settling."),
          0, 1);
    positive(add("settle.tolerance", T::Real, "-", "1e-3",
                 "Settled when |load - workpiece force| / load is below this (and the share "
                 "holds)."));
    range(add("settle.share", T::Real, "-", "0.99",
              "Settled only when the workpieces carry at least this share of the load."),
          0, 1);
    positive(add("settle.max_time", T::Real, "s", "",
                 "Not settled by then: the run stops with exit code 3 (default 100 wave "
                 "transits)."));
    add("settle.failure", T::Boolean, "-", "false", "Beams may break while settling.");
    range(add("settle.check_interval", T::Integer, "-", "100", "Steps between the checks."), 1,
          1e9);

    // [initial]
    add("initial.strain", T::RealList, "-", "[0.0, 0.0, 0.0]",
        "An affine start: each element's centre X starts at X + [ex X_x, ey X_y, ez X_z] "
        "(the body as packed, resting on z = 0), beams and contacts taking the strain; "
        "displacements are measured from X. Mechanical scenes only.");

    // [measure.NAME]: series of a set
    add("measure.*.set", T::String, "-", "", "The set measured.");
    add("measure.*.quantities", T::StringList, "-", "[\"displacement\"]",
        "Series of the set's mean, min and max (force also its sum) per component, of its "
        "temperature, its temperature gradient along z (least squares) and the heat conducted "
        "into it (W), its strain (the diagonal of the displacement gradient, u = a + G X fitted "
        "by least squares over the set: NAME.strain_xx, _yy, _zz), and the axial stress E (L - L0) "
        "/ "
        "L0 of the intact beams joining two of its elements (beam_stress, mean, min, max, "
        "Pa; tension > 0), and its macro stress (stress: the diagonal of the beams' virial "
        "(1 / V) sum -F_j (x_j - x_i)^T over the beams with an end in the set, those with "
        "one counted half, V the set's share of the body's volume; Pa, tension > 0): columns "
        "NAME.quantity_axis_stat in series.csv and results.h5.")
        .choices = {"beam_stress", "displacement", "force",       "heat_flow",
                    "strain",      "stress",       "temperature", "temperature_gradient",
                    "velocity"};
}

} // namespace abrade::core
