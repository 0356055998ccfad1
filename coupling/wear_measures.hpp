#pragma once
// Wear (MODEL.md section 2): an element that had beams and has lost all of them is
// third body; the wear is the third body's volume, its height the cap of the
// body's sphere with that volume (on a box or a cylinder a slab of its base, on a
// disk a segment of its rim). Also where beams broke (heights of broken beams,
// cracks inside the grain).
#include "core/body.hpp"
#include "core/series_table.hpp"
#include "core/state_io.hpp"
#include "mechanics/cohesive_beams.hpp"

#include <nlohmann/json.hpp>

namespace abrade::coupling {

/// Height of the cap of a sphere of radius r whose volume is v (Newton).
double cap_height_for_volume(double r, double v);
/// The height of a circular segment of area a on a circle of radius r (a <= pi r^2).
double segment_height_for_area(double r, double a);

class WearMeasures final : public core::StateOwner {
  public:
    WearMeasures(const core::Body& body, const mechanics::CohesiveBeams* beams);
    /// Breaks the beams over their strength; elements left without any become third
    /// body (and free: the load's holds no longer apply).
    void tear_off(mechanics::CohesiveBeams& beams, std::vector<unsigned char>& fixed, double t);
    /// Effect melting: every grain element above `melting` (K) leaves the body as third
    /// body, its beams broken; then every third-body element above it (those just made
    /// too) is carried off by the workpiece as a molten film: removed from the scene
    /// (mechanics::Removed), its volume still worn. Returns how many grain elements
    /// melted now.
    Index melt(mechanics::CohesiveBeams& beams, mechanics::ElementState& s,
               const std::vector<double>& temperature, double melting, double t);
    /// Effect debris_removal: every third-body element the sliding workpieces rub
    /// (friction power > 0 at the last force evaluation) leaves with them, removed
    /// from the scene as a carried-off molten one is, its volume still worn. Returns
    /// how many left now.
    Index sweep(mechanics::ElementState& s, const std::vector<double>& friction_power);
    /// Sweeping is on (its count is saved and reported only then).
    void enable_sweep() { sweeping_ = true; }
    Index melted() const { return melted_; }
    Index carried_off() const { return carried_off_; }
    /// 1 for third-body elements.
    const std::vector<unsigned char>& third() const { return third_; }
    double volume() const { return volume_; }
    /// The height the volume takes off the body's lowest part, as a solid: a cap of a
    /// spherical body's sphere, a slab of a box's or a cylinder's base, a segment of a
    /// disk's rim.
    double height() const;
    Index broken() const { return broken_; }
    Index third_count() const { return third_count_; }

    /// Series columns: wear_volume, wear_height, third_body_count, broken_beams.
    static std::vector<core::SeriesColumn> columns();
    void add_row(std::vector<double>& row) const;
    /// Also sets the body's set third_body.
    void add_measures(nlohmann::json& m, core::Body& body) const;

    std::string state_group() const override { return "wear"; }
    void save(core::StateWriter& out) const override;
    void restore(const core::StateReader& in) override;

  private:
    const core::Body& body_;
    const mechanics::CohesiveBeams* beams_;
    std::vector<unsigned char> third_, had_beams_;
    std::vector<int> intact_;
    double volume_ = 0.0, onset_ = -1.0, max_height_ = 0.0;
    Index third_count_ = 0, broken_ = 0, without_beams_ = 0, melted_ = 0, carried_off_ = 0;
    double carried_off_hottest_ = 0.0; ///< K, the hottest element at its removal
    bool sweeping_ = false;
    Index swept_ = 0;
    /// Takes element e out of the scene (mechanics::Removed, at rest).
    static void remove(mechanics::ElementState& s, size_t e);
    void make_third(Index e, std::vector<unsigned char>& fixed, double t);
    /// Breaks what `now` lists: elements left without a beam become third body.
    void account(const std::vector<Index>& now, const mechanics::CohesiveBeams& beams,
                 std::vector<unsigned char>& fixed, double t);
};

} // namespace abrade::coupling
