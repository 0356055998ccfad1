#pragma once
// The conditions of a case file ([condition.NAME]): boundary conditions and loads
// on a set (fix, velocity, force, temperature, heat_flux, set_convection), each an
// effect of the registry, built on the scene's stages.
#include "core/case_file.hpp"

#include <string>
#include <vector>

namespace abrade::coupling {

struct Scene;

/// InputError at the condition's table when condition.NAME.k is missing.
void require(const core::CaseFile& c, const std::string& name, const char* k, const char* why);

void build_fix(Scene& s, const std::string& name);
void build_velocity(Scene& s, const std::string& name);
void build_force(Scene& s, const std::string& name);
void build_held_temperature(Scene& s, const std::string& name);
void build_heat_flux(Scene& s, const std::string& name);
void build_set_convection(Scene& s, const std::string& name);

void check_fix(const core::CaseFile& c, const std::string& name);
void check_ramped(const core::CaseFile& c, const std::string& name, const char* value);
void check_velocity(const core::CaseFile& c, const std::string& name);
void check_force(const core::CaseFile& c, const std::string& name);
void check_held_temperature(const core::CaseFile& c, const std::string& name);
void check_heat_flux(const core::CaseFile& c, const std::string& name);
void check_set_convection(const core::CaseFile& c, const std::string& name);

} // namespace abrade::coupling
