#include "coupling/wear_measures.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace abrade::coupling {

double cap_height_for_volume(double r, double v) {
    double h = std::sqrt(v / (kPi * r)); // small cap: v ~ pi h^2 r
    for (int it = 0; it < 50; ++it) {
        const double f = kPi * h * h * (3 * r - h) / 3 - v, df = kPi * (2 * h * r - h * h);
        if (df <= 0) break;
        h -= f / df;
    }
    return h;
}

WearMeasures::WearMeasures(const core::Body& body, const mechanics::CohesiveBeams* beams)
    : body_(body), beams_(beams) {
    const auto n = static_cast<size_t>(body.elements.size());
    third_.assign(n, 0);
    had_beams_.assign(n, 0);
    intact_.assign(n, 0);
    if (beams)
        for (Index k = 0; k < beams->size(); ++k) {
            ++intact_[beams->first()[k]];
            ++intact_[beams->second()[k]];
        }
    for (size_t i = 0; i < n; ++i) {
        had_beams_[i] = intact_[i] > 0;
        if (beams && !had_beams_[i]) ++without_beams_;
    }
}

void WearMeasures::tear_off(mechanics::CohesiveBeams& beams, std::vector<unsigned char>& fixed,
                            double t) {
    account(beams.apply_failure(t), beams, fixed, t);
}

Index WearMeasures::melt(mechanics::CohesiveBeams& beams, mechanics::ElementState& s,
                         const std::vector<double>& temperature, double melting, double t) {
    using namespace mechanics;
    std::vector<unsigned char>& fixed = s.fixed;
    std::vector<unsigned char> molten(temperature.size(), 0);
    Index count = 0;
    for (size_t e = 0; e < temperature.size(); ++e)
        if (!third_[e] && temperature[e] > melting) {
            molten[e] = 1;
            ++count;
            // A rattler of the packing has no beam to lose: it leaves as it is.
            if (!had_beams_[e]) make_third(static_cast<Index>(e), fixed, t);
        }
    if (count > 0) account(beams.break_beams_of(molten, t), beams, fixed, t);
    melted_ += count;
    // Molten third body does not stay between grain and workpiece: the workpiece
    // smears it off. Without this it keeps taking friction heat with nowhere to
    // conduct it (measured: 21,000 C).
    for (size_t e = 0; e < temperature.size(); ++e)
        if (third_[e] && !removed(fixed[e]) && temperature[e] > melting) {
            remove(s, e);
            ++carried_off_;
            carried_off_hottest_ = std::max(carried_off_hottest_, temperature[e]);
        }
    return count;
}

void WearMeasures::remove(mechanics::ElementState& s, size_t e) {
    using namespace mechanics;
    s.fixed[e] = FixX | FixY | FixZ | FixRotation | Removed;
    s.v[e].setZero();
    s.w[e].setZero();
}

Index WearMeasures::sweep(mechanics::ElementState& s, const std::vector<double>& friction_power) {
    Index count = 0;
    for (size_t e = 0; e < third_.size(); ++e)
        if (third_[e] && !mechanics::removed(s.fixed[e]) && friction_power[e] > 0) {
            remove(s, e);
            ++count;
        }
    swept_ += count;
    return count;
}

void WearMeasures::account(const std::vector<Index>& now, const mechanics::CohesiveBeams& beams,
                           std::vector<unsigned char>& fixed, double t) {
    broken_ += static_cast<Index>(now.size());
    for (const Index k : now)
        for (const Index e : {beams.first()[k], beams.second()[k]})
            if (--intact_[e] == 0 && had_beams_[e] && !third_[e]) make_third(e, fixed, t);
}

void WearMeasures::make_third(Index e, std::vector<unsigned char>& fixed, double t) {
    third_[e] = 1;
    ++third_count_;
    volume_ += body_.elements.volume(e);
    max_height_ = std::max(max_height_, body_.elements.position[e].z() + body_.elements.radius[e]);
    fixed[e] = 0; // a torn-off element is free
    if (onset_ < 0) onset_ = t;
}

double segment_height_for_area(double r, double a) {
    if (a <= 0) return 0.0;
    if (a >= kPi * r * r) return 2 * r;
    double h = std::min(2 * r, std::cbrt(9 * a * a / (32 * r))); // small: a ~ 4/3 sqrt(2r) h^1.5
    for (int it = 0; it < 50; ++it) {
        const double w = std::sqrt(std::max(0.0, 2 * r * h - h * h));
        const double f = r * r * std::acos(1 - h / r) - (r - h) * w - a, df = 2 * w;
        if (df <= 0) break;
        h = std::clamp(h - f / df, 0.0, 2 * r);
    }
    return h;
}

double WearMeasures::height() const {
    const core::Shape& s = body_.shape;
    switch (s.kind) {
    case core::ShapeKind::HalfSphere:
    case core::ShapeKind::Cap:
    case core::ShapeKind::Sphere:
        return cap_height_for_volume(s.radius, volume_);
    case core::ShapeKind::Box: // standing on its x-y face
        return volume_ / (s.size.x() * s.size.y());
    case core::ShapeKind::Cylinder: // standing on its end face
        return volume_ / (kPi * s.radius * s.radius);
    case core::ShapeKind::Disk: // standing on its rim, its thickness along y
        return segment_height_for_area(s.radius, volume_ / s.height);
    }
    return 0.0;
}

std::vector<core::SeriesColumn> WearMeasures::columns() {
    return {{"wear_volume", "m^3", "wear_volume_mm3", 1e9},
            {"wear_height", "m", "wear_height_um", 1e6},
            {"third_body_count", "-", "third_body_count"},
            {"broken_beams", "-", "broken_beams"}};
}

void WearMeasures::add_row(std::vector<double>& row) const {
    row.insert(row.end(), {volume_, height(), static_cast<double>(third_count_),
                           static_cast<double>(broken_)});
}

void WearMeasures::add_measures(nlohmann::json& m, core::Body& body) const {
    std::vector<Index> third;
    for (Index i = 0; i < static_cast<Index>(third_.size()); ++i)
        if (third_[i]) third.push_back(i);
    body.sets.set("third_body", third);

    // Where beams broke: heights of broken beams (reference midpoints), and the cracks
    // inside the grain (broken beams whose two elements are both still grain).
    std::vector<double> heights;
    Index cracks = 0;
    if (beams_)
        for (Index k = 0; k < beams_->size(); ++k) {
            if (!beams_->broken()[k]) continue;
            const Index a = beams_->first()[k], b = beams_->second()[k];
            heights.push_back(0.5 *
                              (body.elements.position[a].z() + body.elements.position[b].z()));
            if (!third_[a] && !third_[b]) ++cracks;
        }
    std::sort(heights.begin(), heights.end());
    auto quantile = [&](double q) {
        if (heights.empty()) return 0.0;
        return 1e6 * heights[static_cast<size_t>(q * static_cast<double>(heights.size() - 1))];
    };
    m["broken_beam_height_um"] = {
        {"median", quantile(0.5)}, {"p90", quantile(0.9)}, {"max", quantile(1.0)}};
    m["cracks_in_grain"] = cracks;
    // Where the third body came from: the share that started (packed positions, the
    // body on z = 0) below the wear height plus one mean element diameter.
    if (third_count_ > 0) {
        const double limit = height() + 2.0 * body.report.mean_radius;
        Index below = 0;
        for (const Index i : third)
            if (body.elements.position[i].z() < limit) ++below;
        m["third_body_from_the_contact_share"] =
            static_cast<double>(below) / static_cast<double>(third.size());
    }
    m["elements_without_beams"] = without_beams_;
    m["wear_volume_mm3"] = volume_ * 1e9;
    m["max_detached_height_um"] = 1e6 * max_height_;
    m["wear_onset_ms"] = onset_ < 0 ? nlohmann::json(nullptr) : nlohmann::json(onset_ * 1e3);
    m["third_body_count"] = third_count_;
    m["broken_beams"] = broken_;
    m["melted_elements"] = melted_;
    m["carried_off_elements"] = carried_off_;
    if (carried_off_ > 0) m["carried_off_hottest_C"] = carried_off_hottest_ - kZeroCelsius;
    if (sweeping_) m["swept_elements"] = swept_;
}

void WearMeasures::save(core::StateWriter& out) const {
    out.flags("third_body", third_);
    out.ints("intact_beams", intact_);
    out.real("wear_volume", volume_);
    out.real("onset", onset_);
    out.real("max_height", max_height_);
    out.count("third_count", third_count_);
    out.count("broken_count", broken_);
    out.count("melted_count", melted_);
    out.count("carried_off_count", carried_off_);
    out.real("carried_off_hottest", carried_off_hottest_);
    if (sweeping_) out.count("swept_count", swept_);
}

void WearMeasures::restore(const core::StateReader& in) {
    std::vector<unsigned char> third = in.flags("third_body");
    std::vector<int> intact = in.ints("intact_beams");
    if (third.size() != third_.size() || intact.size() != intact_.size())
        throw std::runtime_error("restart: the checkpoint's wear does not match this scene");
    third_ = std::move(third);
    intact_ = std::move(intact);
    volume_ = in.real("wear_volume");
    onset_ = in.real("onset");
    max_height_ = in.real("max_height");
    third_count_ = static_cast<Index>(in.count("third_count"));
    broken_ = static_cast<Index>(in.count("broken_count"));
    melted_ = static_cast<Index>(in.count("melted_count"));
    carried_off_ = static_cast<Index>(in.count("carried_off_count"));
    carried_off_hottest_ = in.real("carried_off_hottest");
    if (sweeping_) swept_ = static_cast<Index>(in.count("swept_count"));
}

} // namespace abrade::coupling
