#pragma once
// The workpieces of a case: the planes of its [plane.NAME] tables, or, without any,
// the paper's workpiece, the plane z = 0 under the body sliding along
// workpiece.sliding_direction at workpiece.speed. Each plane's friction defaults to
// contact.friction.
#include "core/case_file.hpp"
#include "mechanics/workpiece.hpp"

#include <string>
#include <vector>

namespace abrade::coupling {

std::vector<mechanics::Workpiece> workpieces(const core::CaseFile& c);

/// InputError at the key: a normal or a direction of zero length, a sliding direction
/// off its plane, planes without the effect plane_contact, planes beside [workpiece]
/// keys, heat from the workpiece with more than one plane.
void check_workpieces(const core::CaseFile& c, const std::vector<std::string>& effects);

} // namespace abrade::coupling
