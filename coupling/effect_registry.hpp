#pragma once
// The effect registry: one entry per effect a case can list. The case reader's
// choices, the needs and excludes checks, `abrade effects` (docs/effects.md) and
// the scene builder all read it; no other place lists effect names. A new effect
// is its own file pair plus one entry here.
#include "core/case_file.hpp"
#include "core/shape.hpp"

#include <string>
#include <vector>

namespace abrade::coupling {

struct Scene;

struct EffectLink {
    std::string effect;
    std::string why; ///< printed in the error
};

struct Effect {
    std::string name;
    std::string doc;  ///< one line
    std::string room; ///< where it is implemented: mechanics, thermal or coupling
    std::vector<EffectLink> needs, excludes;
    std::vector<std::string> keys; ///< case keys it reads
    std::string state;             ///< what it owns and a checkpoint saves ("" for none)
    bool mechanical = false;       ///< it runs in the mechanical step loop
    /// Adds the effect to a scene; called in registry order (an effect after those it
    /// needs), once the scene's common parts exist.
    void (*build)(Scene&) = nullptr;
    /// Checks of its keys that need no body (before packing), or null.
    void (*check)(const core::CaseFile&, const core::Shape&) = nullptr;
    /// A condition ([condition.NAME] with type = this name): built once per condition
    /// on its set, after the listed effects; its keys are condition.NAME.*.
    void (*build_condition)(Scene&, const std::string& name) = nullptr;
    void (*check_condition)(const core::CaseFile&, const std::string& name) = nullptr;
    /// What a condition holds on its set ("motion", "temperature" or "heat"): two
    /// conditions on one set conflict when both hold motion, or one holds the
    /// temperature and the other the temperature or heat.
    std::string holds = "";
};

/// Every effect, in build order.
const std::vector<Effect>& effect_registry();
const Effect* find_effect(const std::string& name);
/// True when any of the effects runs in the mechanical step loop.
bool any_mechanical(const std::vector<std::string>& effects);
/// Whether the effect is in the list (sorted or not).
bool listed(const std::vector<std::string>& effects, const std::string& effect);

/// Checks a case's effects.list and its conditions: every name known, none twice,
/// every need met, no exclusion broken, each condition's type, set and keys
/// (InputError at the key's line). Returns the effects sorted, with the conditions'
/// types among them.
std::vector<std::string> checked_effects(const core::CaseFile& c);

/// The listed effects' own checks of their keys, and run.t_end > 0 when any is listed.
void check_effect_keys(const core::CaseFile& c, const core::Shape& shape,
                       const std::vector<std::string>& effects);

/// `abrade effects`: the registry as text or as a Markdown table (docs/effects.md).
std::string describe_effects(bool markdown);

} // namespace abrade::coupling
