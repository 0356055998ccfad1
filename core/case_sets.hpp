#pragma once
// Sets from the case file ([set.NAME]): elements by region (box, sphere, cylinder,
// half space, near a boundary part, a file of ids, all), or combined from other sets
// (union, intersection, difference; built-in sets included, in any order). Each is
// stored in the body's named sets; an empty set is refused unless allow_empty.
#include "core/body.hpp"
#include "core/case_file.hpp"

namespace abrade::core {

/// Checks what needs no body (before packing): every set has a region or one
/// combination, the region's keys are there, combinations name known sets, no cycle.
void check_case_sets(const CaseFile& c, const std::vector<std::string>& builtin);
/// Builds them into body.sets (after the built-in sets). InputError at the set's line.
void make_case_sets(const CaseFile& c, Body& body);

} // namespace abrade::core
