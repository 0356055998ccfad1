#pragma once
// From a case file to the packing parameters and the named sets of a body.
#include "core/body.hpp"
#include "core/case_file.hpp"
#include "core/packing.hpp"

namespace abrade::core {

/// Reads [body], checks the keys against each other (InputError at their line).
PackingParams packing_params(const CaseFile& c);
/// Fills pressure_surface, contact_layer, bottom_zone / top_zone (when asked) and an
/// empty third_body. Checks [sets] against the body (a zone plane above the body, an
/// empty set are errors).
void make_sets(const CaseFile& c, Body& body);

} // namespace abrade::core
