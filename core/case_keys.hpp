#pragma once
// Every key a case file may hold, with its type, unit, default, range and one
// line of doc. The reader validates against this table and `abrade keys` prints it,
// so the code and the docs share one source.
#include <string>
#include <vector>

namespace abrade::core {

enum class KeyType { Real, Integer, Boolean, String, RealList, StringList };

struct KeySpec {
    std::string path; ///< dotted, e.g. "body.dispersion"
    KeyType type;
    std::string unit;          ///< SI unit of the value ("-" for none); "degC" for temperatures
    std::string default_value; ///< as TOML text; empty when there is no default
    std::string doc;
    double min = -1e308; ///< allowed range (numbers and list items)
    double max = 1e308;
    bool min_exclusive = false;
    bool max_exclusive = false;
    std::vector<std::string> choices; ///< for strings and string lists; empty = any
    bool allow_infinite = false;      ///< numbers may be +inf (TOML `inf`)
};

/// The whole table, sorted by path.
const std::vector<KeySpec>& case_keys();
/// The spec of a key, or nullptr. A key of a named table, such as set.clamp.region,
/// is found under its table's wildcard path, set.*.region.
const KeySpec* find_key(const std::string& path);
/// table.NAME.key -> table.*.key; other paths unchanged.
std::string wildcard_path(const std::string& path);
std::string to_string(KeyType type);
/// Plain-text and Markdown listings (for `abrade keys`).
std::string describe_keys(bool markdown);

} // namespace abrade::core
