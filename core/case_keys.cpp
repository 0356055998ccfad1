#include "core/case_keys.hpp"

#include <algorithm>
#include <sstream>

namespace abrade::core {

namespace {
constexpr double kBig = 1e308;

std::vector<KeySpec> make_keys() {
    using T = KeyType;
    std::vector<KeySpec> k;
    // add(path, type, unit, default, doc) returns the spec, to set a range or choices on.
    auto add = [&k](std::string path, T type, std::string unit, std::string def,
                    std::string doc) -> KeySpec& {
        KeySpec s;
        s.path = std::move(path);
        s.type = type;
        s.unit = std::move(unit);
        s.default_value = std::move(def);
        s.doc = std::move(doc);
        return k.emplace_back(std::move(s));
    };
    auto positive = [](KeySpec& s) {
        s.min = 0;
        s.min_exclusive = true;
    };
    auto range = [](KeySpec& s, double lo, double hi) {
        s.min = lo;
        s.max = hi;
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

    // [output]
    add("output.vtk", T::Boolean, "-", "true", "Write vtk/elements.pvd and vtk/beams.pvd.");

    std::sort(k.begin(), k.end(),
              [](const KeySpec& a, const KeySpec& b) { return a.path < b.path; });
    return k;
}
} // namespace

const std::vector<KeySpec>& case_keys() {
    static const std::vector<KeySpec> keys = make_keys();
    return keys;
}

const KeySpec* find_key(const std::string& path) {
    const auto& keys = case_keys();
    const auto it =
        std::lower_bound(keys.begin(), keys.end(), path,
                         [](const KeySpec& k, const std::string& p) { return k.path < p; });
    return it != keys.end() && it->path == path ? &*it : nullptr;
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
