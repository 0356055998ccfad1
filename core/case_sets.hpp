#pragma once
// Sets from the case file ([set.NAME]): elements by region (box, sphere, cylinder,
// half space, near a boundary part, a file of ids, all), or combined from other sets
// (union, intersection, difference; built-in sets included, in any order). Each is
// stored in the body's named sets; an empty set is refused unless allow_empty.
#include "core/body.hpp"
#include "core/case_file.hpp"

namespace abrade::core {

/// The sets a body may have without the case defining them (body_builder.cpp makes
/// them; the zones only with sets.zone_height, pressure_surface on a flat top).
inline const std::vector<std::string>& builtin_sets() {
    static const std::vector<std::string> names{"bonded",           "bottom_zone", "contact_layer",
                                                "pressure_surface", "third_body",  "top_zone"};
    return names;
}
/// Checks what needs no body (before packing): every set has a region or one
/// combination, the region's keys are there, combinations name known sets, no cycle,
/// and every key that names a set (condition.*.set, measure.*.set, damping.set,
/// micro.failure_set, thermal.fixed_sets) names a built-in or a [set.NAME]. Whether
/// this body has a built-in set, and whether it is empty, is checked once it exists.
void check_case_sets(const CaseFile& c);
/// Builds them into body.sets (after the built-in sets). InputError at the set's line.
void make_case_sets(const CaseFile& c, Body& body);

} // namespace abrade::core
