#include "mechanics/energy_watch.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <sstream>

namespace abrade::mechanics {

namespace {

// Whether every component of the vectors is finite. An inf's or a NaN's exponent bits
// are all set: an OR of integer tests over the values vectorises, where a test and a
// branch per vector does not, so the common case, all finite, is one quick pass.
bool all_finite(const std::vector<Vec3>& v) {
    constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL;
    if (v.empty()) return true;
    const double* p = v.front().data();
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 holds its three doubles, unpadded");
    const std::size_t n = 3 * v.size();
    std::uint64_t bad = 0;
    for (std::size_t k = 0; k < n; ++k) {
        std::uint64_t bits;
        std::memcpy(&bits, p + k, sizeof bits);
        bad |= static_cast<std::uint64_t>((bits & kExponent) == kExponent);
    }
    return bad == 0;
}

} // namespace

double EnergyWatch::check(long step, double t, bool check_energy, const ElementState& s,
                          const std::vector<Vec3>& load, const CohesiveBeams* beams,
                          double other_power) {
    auto fail_if = [&](bool bad, const char* field, Index i, const Vec3& value) {
        if (!bad) return;
        std::ostringstream os;
        os << "non-finite " << field << " (" << value.x() << ", " << value.y() << ", " << value.z()
           << ") of element " << i << " at t = " << t << " s (step " << step << ")";
        throw NumericalError(os.str());
    };
    const Index n = s.size();
    const bool finite = all_finite(s.f) && all_finite(s.torque) && all_finite(s.x) &&
                        all_finite(s.v) && all_finite(s.w);
    if (!finite) // name the first element and field that is not
        for (Index i = 0; i < n; ++i) {
            fail_if(!s.f[i].allFinite(), "force", i, s.f[i]);
            fail_if(!s.torque[i].allFinite(), "torque", i, s.torque[i]);
            fail_if(!s.x[i].allFinite(), "position", i, s.x[i]);
            fail_if(!s.v[i].allFinite(), "velocity", i, s.v[i]);
            fail_if(!s.w[i].allFinite(), "angular velocity", i, s.w[i]);
        }
    double load_power = 0.0;
    for (Index i = 0; i < n; ++i)
        load_power += load[i].dot(s.v[i]);
    work_ += dt_ * (std::abs(load_power) + other_power);
    if (!check_energy) return 0.0;
    const double ke = s.kinetic_energy();
    Index worst = 0;
    for (Index i = 0; i < n; ++i)
        if (s.mass[i] * s.v[i].squaredNorm() > s.mass[worst] * s.v[worst].squaredNorm()) worst = i;
    const double strain = beams ? beams->strain_energy(s) : 0.0;
    // Friction and contacts can only feed so much.
    const double bound = 100.0 * (work_ + stored0_ + total_load_ * 1e-6) + 1e-9;
    // A thousandfold rise over ten steps above a floor is not physics.
    const double floor = 1e-3 * total_load_ * length_ + 1e-15;
    const bool runaway = ke + strain > floor && ke + strain > 1e3 * last_energy_;
    last_energy_ = ke + strain;
    if (strain > 0) ke_ratio_max_ = std::max(ke_ratio_max_, ke / strain);
    if (!std::isfinite(ke) || ke + strain > bound || runaway) {
        std::ostringstream os;
        os << "unstable integration: mechanical energy " << ke + strain << " J ("
           << (runaway ? "a thousandfold rise in ten steps" : "over 100x the work done")
           << ", work of the load " << work_ << " J, stored at the start " << stored0_
           << " J) at t = " << t << " s (step " << step << ", dt " << dt_
           << " s, critical estimate " << crit_.dt << " s); fastest element " << worst << " at ("
           << s.x[worst].transpose() << ") m";
        if (!unbooked_.empty())
            os << " (or " << unbooked_ << ", whose energy the watch does not book)";
        throw NumericalError(os.str());
    }
    return strain;
}

void EnergyWatch::note_grain(double kinetic, double rigid, double elastic, double third_kinetic) {
    if (elastic > 0) {
        grain_ratio_max_ = std::max(grain_ratio_max_, kinetic / elastic);
        internal_ratio_max_ = std::max(internal_ratio_max_, (kinetic - rigid) / elastic);
        grain_window_ = std::max(grain_window_, kinetic / elastic);
        internal_window_ = std::max(internal_window_, (kinetic - rigid) / elastic);
    }
    third_ke_max_ = std::max(third_ke_max_, third_kinetic);
}

void EnergyWatch::note_depth(double depth, Index i, Index j, long step, double t) {
    const bool first_deep = depth >= 0.5 * kDepthLimit && depth_max_ < 0.5 * kDepthLimit;
    depth_max_ = std::max(depth_max_, depth);
    if (depth < 0.5 * kDepthLimit) return;
    std::ostringstream os;
    os << "element " << i << " overlaps "
       << (j < 0 ? std::string("the workpiece") : "element " + std::to_string(j)) << " by " << depth
       << " of " << (j < 0 ? "its" : "the smaller") << " radius at t = " << t << " s (step " << step
       << ")";
    const std::string where = os.str();
    const char* why = "the contacts are too soft for the forces or speeds on them (an overlap "
                      "is about a force over contact.stiffness, or a closing speed times sqrt(mass "
                      "/ contact.stiffness)): raise contact.stiffness, or lower the load or the "
                      "speeds";
    if (depth >= kDepthLimit) {
        std::ostringstream unstable;
        if (dt_ > crit_.dt)
            unstable << "; the time step " << dt_ << " s is above the critical estimate "
                     << crit_.dt << " s: an unstable integration is the likelier cause";
        throw NumericalError("contact overlap past its meaning: " + where + "; " + why +
                             unstable.str());
    }
    if (first_deep)
        std::cerr << "abrade: warning: " << where << ", where a linear contact is meant for "
                  << "small overlaps; " << why << "\n";
}

std::pair<double, double> EnergyWatch::take_grain_window() {
    const std::pair<double, double> w{grain_window_, internal_window_};
    grain_window_ = internal_window_ = 0.0;
    return w;
}

void EnergyWatch::save(core::StateWriter& out) const {
    out.real("work", work_);
    out.real("last_energy", last_energy_);
    out.real("contact_energy_at_start", stored0_);
    out.real("kinetic_to_elastic_max", ke_ratio_max_);
    out.real("grain_kinetic_to_elastic_max", grain_ratio_max_);
    out.real("grain_internal_kinetic_to_elastic_max", internal_ratio_max_);
    out.real("third_body_kinetic_max", third_ke_max_);
    out.real("grain_window", grain_window_);
    out.real("grain_internal_window", internal_window_);
    out.real("contact_depth_max", depth_max_);
}

void EnergyWatch::restore(const core::StateReader& in) {
    work_ = in.real("work");
    last_energy_ = in.real("last_energy");
    stored0_ = in.real("contact_energy_at_start");
    ke_ratio_max_ = in.real("kinetic_to_elastic_max");
    grain_ratio_max_ = in.real("grain_kinetic_to_elastic_max");
    internal_ratio_max_ = in.real("grain_internal_kinetic_to_elastic_max");
    third_ke_max_ = in.real("third_body_kinetic_max");
    grain_window_ = in.real("grain_window");
    internal_window_ = in.real("grain_internal_window");
    depth_max_ = in.real("contact_depth_max");
}

} // namespace abrade::mechanics
