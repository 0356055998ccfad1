#pragma once
// The builders of the effect registry's entries (effect_registry.cpp): each adds
// its effect to a scene's parts.
namespace abrade::coupling {

struct Scene;

void build_beams(Scene& s);
void build_two_zone(Scene& s);
void build_failure(Scene& s);
void build_plane_contact(Scene& s);
void build_friction(Scene& s);
void build_pair_contact(Scene& s);
void build_adhesion(Scene& s);
void build_pair_friction(Scene& s);
void build_load(Scene& s);
void build_servo_descent(Scene& s);
void build_settling(Scene& s);
void build_melting(Scene& s);
void build_debris_removal(Scene& s);
void build_conduction(Scene& s);
void build_flux(Scene& s);
void build_convection(Scene& s);
void build_cut_sink(Scene& s);
void build_contact_flux(Scene& s);
void build_friction_heating(Scene& s);
void build_interface_limit(Scene& s);
void build_contact_conduction(Scene& s);
void build_temperature_stiffness(Scene& s);
void build_temperature_strength(Scene& s);
void build_ductile_transition(Scene& s);
void build_thermal_expansion(Scene& s);

} // namespace abrade::coupling
