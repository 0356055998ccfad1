#include "core/case_file.hpp"

#include "core/errors.hpp"

#include <toml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace abrade::core {

namespace {

using TomlValue = toml::basic_value<toml::discard_comments, std::map, std::vector>;

// Unit suffixes a string value may carry, by the SI unit of the key.
double unit_factor(const std::string& si, const std::string& given) {
    static const std::map<std::string, std::map<std::string, double>> table = {
        {"m", {{"m", 1}, {"mm", 1e-3}, {"um", 1e-6}, {"nm", 1e-9}}},
        {"s", {{"s", 1}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9}}},
        {"W/m2K", {{"W/m2K", 1}}},
        {"m/s", {{"m/s", 1}}},
        {"Pa", {{"Pa", 1}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}}},
        {"N", {{"N", 1}, {"mN", 1e-3}, {"uN", 1e-6}}},
        {"W/m2", {{"W/m2", 1}, {"W/mm2", 1e6}}},
        {"kg", {{"kg", 1}, {"g", 1e-3}}},
    };
    const auto dim = table.find(si);
    if (dim == table.end()) return 0.0;
    const auto u = dim->second.find(given);
    return u == dim->second.end() ? 0.0 : u->second;
}

std::string units_for(const std::string& si) {
    static const std::map<std::string, std::string> names = {
        {"m", "m, mm, um, nm"}, {"s", "s, ms, us, ns"},  {"Pa", "Pa, kPa, MPa, GPa"},
        {"N", "N, mN, uN"},     {"W/m2", "W/m2, W/mm2"}, {"kg", "kg, g"}};
    const auto it = names.find(si);
    return it == names.end() ? "" : it->second;
}

// What a value is, in the words of an error message ("got 1.5", "got a list").
std::string type_name(const TomlValue& v) {
    std::ostringstream os;
    if (v.is_floating())
        os << std::setprecision(17) << v.as_floating();
    else if (v.is_integer())
        os << v.as_integer();
    else if (v.is_boolean())
        os << (v.as_boolean() ? "true" : "false");
    else if (v.is_string())
        os << '"' << v.as_string().str << '"';
    else if (v.is_array())
        os << "a list";
    else if (v.is_table())
        os << "a table";
    else
        os << "a date or time";
    return os.str();
}

int line_of(const TomlValue& v) {
    return static_cast<int>(v.location().line());
}

std::string valid_keys_of(const std::string& table) {
    std::string out;
    const std::string wild = wildcard_path(table + ".x");
    const std::string wild_table = wild.substr(0, wild.rfind('.'));
    for (const auto& k : case_keys()) {
        const auto dot = k.path.rfind('.');
        const std::string t = dot == std::string::npos ? "" : k.path.substr(0, dot);
        if (t == table || t == wild_table)
            out += (out.empty() ? "" : ", ") + k.path.substr(dot + 1);
    }
    return out;
}

// A top-level table of named tables ([set.NAME]) has keys only under "set.*".
bool is_named_table(const std::string& table) {
    const std::string prefix = table + ".*.";
    for (const auto& k : case_keys())
        if (k.path.rfind(prefix, 0) == 0) return true;
    return false;
}

std::string valid_tables() {
    std::string out, last;
    for (const auto& k : case_keys()) {
        const std::string t = k.path.substr(0, k.path.find('.'));
        if (t != last) out += (out.empty() ? "" : ", ") + ("[" + t + "]");
        last = t;
    }
    return out;
}

struct Converter {
    const KeySpec& spec;
    const std::string& source;

    [[noreturn]] void fail(int line, const std::string& what) const {
        throw InputError(source, line, "key '" + spec.path + "': " + what);
    }
    double number(const TomlValue& v) const {
        if (v.is_floating()) return v.as_floating();
        if (v.is_integer()) return static_cast<double>(v.as_integer());
        if (v.is_string()) {
            const std::string& s = v.as_string();
            std::istringstream is(s);
            double x = 0;
            std::string unit;
            if (is >> x >> unit) {
                const double f = unit_factor(spec.unit, unit);
                if (f > 0) return x * f;
            }
            const std::string units = units_for(spec.unit);
            fail(line_of(v),
                 "expected a number in " + spec.unit +
                     (units.empty() ? "" : " (or a string with a unit: " + units + ")") +
                     ", got \"" + s + "\"");
        }
        fail(line_of(v), "expected a number (" + spec.unit + "), got " + type_name(v));
    }
    void check_range(double x, int line) const {
        if (spec.allow_infinite && x == std::numeric_limits<double>::infinity()) return;
        if (!std::isfinite(x)) fail(line, "expected a finite number");
        const bool low = spec.min_exclusive ? x <= spec.min : x < spec.min;
        const bool high = spec.max_exclusive ? x >= spec.max : x > spec.max;
        if (low || high) {
            std::ostringstream os;
            os << "value " << x << " out of range: expected ";
            if (spec.min > -1e307) os << (spec.min_exclusive ? "> " : ">= ") << spec.min;
            if (spec.min > -1e307 && spec.max < 1e307) os << " and ";
            if (spec.max < 1e307) os << (spec.max_exclusive ? "< " : "<= ") << spec.max;
            fail(line, os.str());
        }
    }
    void check_choice(const std::string& s, int line) const {
        if (spec.choices.empty()) return;
        for (const auto& c : spec.choices)
            if (c == s) return;
        std::string list;
        for (const auto& c : spec.choices)
            list += (list.empty() ? "" : ", ") + c;
        fail(line, "unknown value \"" + s + "\"; expected one of: " + list);
    }
    CaseFile::Value convert(const TomlValue& v) const {
        CaseFile::Value out{spec.type, {}, {}, false, line_of(v), source};
        switch (spec.type) {
        case KeyType::Real: {
            const double x = number(v);
            check_range(x, out.line);
            out.reals = {x};
            break;
        }
        case KeyType::Integer: {
            if (!v.is_integer()) fail(out.line, "expected an integer, got " + type_name(v));
            const double x = static_cast<double>(v.as_integer());
            check_range(x, out.line);
            out.reals = {x};
            break;
        }
        case KeyType::Boolean:
            if (!v.is_boolean()) fail(out.line, "expected true or false, got " + type_name(v));
            out.flag = v.as_boolean();
            break;
        case KeyType::String:
            if (!v.is_string()) fail(out.line, "expected a string, got " + type_name(v));
            check_choice(v.as_string(), out.line);
            out.strings = {v.as_string()};
            break;
        case KeyType::RealList:
            if (!v.is_array()) fail(out.line, "expected a list of numbers, got " + type_name(v));
            for (const auto& item : v.as_array()) {
                const double x = number(item);
                check_range(x, line_of(item) > 0 ? line_of(item) : out.line);
                out.reals.push_back(x);
            }
            break;
        case KeyType::StringList:
            if (!v.is_array()) fail(out.line, "expected a list of strings, got " + type_name(v));
            for (const auto& item : v.as_array()) {
                if (!item.is_string()) fail(out.line, "expected strings in the list");
                check_choice(item.as_string(), out.line);
                out.strings.push_back(item.as_string());
            }
            break;
        }
        return out;
    }
};

// TOML is UTF-8. toml11 3.7 reads past its buffer on some invalid sequences inside
// strings (found by the fuzzer, tests/fuzz/regressions), so the reader checks the
// encoding first: well-formed, shortest form, no surrogates, at most U+10FFFF.
void check_utf8(const std::string& text, const std::string& name) {
    int line = 1, column = 1;
    for (size_t i = 0; i < text.size(); ++column) {
        const auto b = static_cast<unsigned char>(text[i]);
        if (b == '\n') {
            ++line;
            column = 0;
        }
        int len = 0;
        unsigned cp = 0, min = 0;
        if (b < 0x80)
            len = 1, cp = b;
        else if ((b & 0xE0) == 0xC0)
            len = 2, cp = b & 0x1Fu, min = 0x80;
        else if ((b & 0xF0) == 0xE0)
            len = 3, cp = b & 0x0Fu, min = 0x800;
        else if ((b & 0xF8) == 0xF0)
            len = 4, cp = b & 0x07u, min = 0x10000;
        bool ok = len > 0 && i + static_cast<size_t>(len) <= text.size();
        for (int k = 1; ok && k < len; ++k) {
            const auto c = static_cast<unsigned char>(text[i + static_cast<size_t>(k)]);
            ok = (c & 0xC0) == 0x80;
            cp = (cp << 6) | (c & 0x3Fu);
        }
        ok = ok && cp >= min && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
        if (!ok) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", b);
            throw InputError(name, line,
                             "not valid UTF-8 (byte " + std::string(hex) + " at column " +
                                 std::to_string(column) + "); case files are UTF-8 text");
        }
        i += static_cast<size_t>(len);
    }
}

TomlValue parse_toml(const std::string& text, const std::string& name) {
    check_utf8(text, name);
    std::istringstream is(text);
    try {
        return toml::parse<toml::discard_comments, std::map, std::vector>(is, name);
    } catch (const toml::syntax_error& e) {
        // toml11's message is multi-line with a source excerpt; keep it after ours.
        throw InputError(name, static_cast<int>(e.location().line()),
                         std::string("TOML syntax error:\n") + e.what());
    }
}

void flatten(const TomlValue& table, const std::string& prefix, const std::string& source,
             std::map<std::string, CaseFile::Value>& out) {
    for (const auto& [key, v] : table.as_table()) {
        const std::string path = prefix.empty() ? key : prefix + "." + key;
        if (v.is_table()) {
            if (prefix.empty() && valid_keys_of(path).empty() && !is_named_table(path))
                throw InputError(source, line_of(v),
                                 "unknown table [" + path + "]; valid tables: " + valid_tables());
            flatten(v, path, source, out);
            continue;
        }
        const KeySpec* spec = find_key(path);
        if (prefix.empty() == false && prefix.find('.') == std::string::npos &&
            is_named_table(prefix) && !spec)
            throw InputError(source, line_of(v),
                             "[" + prefix + "] holds named tables: write [" + prefix +
                                 ".NAME] with " + valid_keys_of(prefix + ".NAME") + "; '" + key +
                                 "' is not one");
        if (!spec) {
            const std::string t = prefix;
            const std::string valid = valid_keys_of(t);
            throw InputError(source, line_of(v),
                             "unknown key '" + path + "'" +
                                 (valid.empty() ? "; valid tables: " + valid_tables()
                                                : "; valid keys in [" + t + "]: " + valid));
        }
        out[path] = Converter{*spec, source}.convert(v);
    }
}

} // namespace

void CaseFile::apply(const std::string& text, const std::string& source, bool is_override) {
    std::map<std::string, Value> parsed;
    flatten(parse_toml(text, source), "", source, parsed);
    for (auto& [path, value] : parsed) {
        if (is_override) value.line = 0;
        values_[path] = std::move(value);
    }
}

CaseFile CaseFile::from_string(const std::string& text, const std::string& name,
                               const std::vector<std::string>& overrides) {
    CaseFile c;
    c.file_ = name;
    c.dir_ = std::filesystem::path(name).parent_path();
    c.apply(text, name, false);
    for (const std::string& o : overrides) {
        const auto eq = o.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError("--set", 0, "expected key=value, got '" + o + "'");
        std::string key = o.substr(0, eq), val = o.substr(eq + 1);
        // A bare word that is not a TOML literal is taken as a string.
        auto trim = [](std::string s) {
            s.erase(0, s.find_first_not_of(" \t"));
            s.erase(s.find_last_not_of(" \t") + 1);
            return s;
        };
        key = trim(key);
        val = trim(val);
        const bool literal =
            !val.empty() &&
            (val.front() == '"' || val.front() == '[' || val == "true" || val == "false" ||
             val.find_first_not_of("0123456789+-.eE_") == std::string::npos);
        const auto dot = key.rfind('.');
        if (dot == std::string::npos)
            throw InputError("--set", 0, "expected a dotted key like body.seed, got '" + key + "'");
        // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + string&&.
        std::string doc("[");
        doc.append(key, 0, dot).append("]\n").append(key, dot + 1).append(" = ");
        if (literal)
            doc.append(val);
        else
            doc.append(1, '"').append(val).append(1, '"');
        doc.append("\n");
        c.apply(doc, "--set " + o, true);
    }
    return c;
}

CaseFile CaseFile::load(const std::filesystem::path& file,
                        const std::vector<std::string>& overrides) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string(), 0, "cannot open the case file");
    std::ostringstream text;
    text << in.rdbuf();
    return from_string(text.str(), file.string(), overrides);
}

const CaseFile::Value& CaseFile::value_or_default(const std::string& path, KeyType want) const {
    const KeySpec* spec = find_key(path);
    if (!spec) throw std::logic_error("the code asked for undocumented key " + path);
    if (spec->type != want) throw std::logic_error("key " + path + " asked as the wrong type");
    if (const auto it = values_.find(path); it != values_.end()) return it->second;
    if (const auto it = defaults_.find(path); it != defaults_.end()) return it->second;
    if (spec->default_value.empty())
        throw InputError(file_, 0, "missing key '" + path + "': " + spec->doc);
    std::map<std::string, Value> parsed;
    const auto dot = path.rfind('.');
    flatten(parse_toml("[" + path.substr(0, dot) + "]\n" + path.substr(dot + 1) + " = " +
                           spec->default_value + "\n",
                       "<default>"),
            "", "<default>", parsed);
    return defaults_[path] = parsed.at(path);
}

double CaseFile::real(const std::string& path) const {
    return value_or_default(path, KeyType::Real).reals.at(0);
}
std::optional<double> CaseFile::real_if(const std::string& path) const {
    if (!has(path)) return std::nullopt;
    return real(path);
}
long CaseFile::integer(const std::string& path) const {
    return static_cast<long>(value_or_default(path, KeyType::Integer).reals.at(0));
}
bool CaseFile::boolean(const std::string& path) const {
    return value_or_default(path, KeyType::Boolean).flag;
}
std::string CaseFile::string(const std::string& path) const {
    return value_or_default(path, KeyType::String).strings.at(0);
}
std::vector<double> CaseFile::reals(const std::string& path) const {
    return value_or_default(path, KeyType::RealList).reals;
}
std::vector<std::string> CaseFile::strings(const std::string& path) const {
    return value_or_default(path, KeyType::StringList).strings;
}

int CaseFile::line(const std::string& path) const {
    const auto it = values_.find(path);
    return it == values_.end() ? 0 : it->second.line;
}

void CaseFile::fail(const std::string& path, const std::string& what) const {
    const auto it = values_.find(path);
    if (it == values_.end())
        throw InputError(file_, 0, "key '" + path + "' (its default): " + what);
    throw InputError(it->second.source, it->second.line, "key '" + path + "': " + what);
}

std::vector<std::string> CaseFile::names(const std::string& table) const {
    std::vector<std::string> out;
    const std::string prefix = table + ".";
    for (const auto& [path, v] : values_) {
        if (path.rfind(prefix, 0) != 0) continue;
        const auto end = path.find('.', prefix.size());
        if (end == std::string::npos) continue;
        std::string name = path.substr(prefix.size(), end - prefix.size());
        if (out.empty() || out.back() != name) out.push_back(std::move(name));
    }
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

int CaseFile::table_line(const std::string& table) const {
    int line = 0;
    for (const auto& [path, v] : values_)
        if (path.rfind(table + ".", 0) == 0 && v.line > 0 && (line == 0 || v.line < line))
            line = v.line;
    return line;
}

std::map<std::string, std::string> CaseFile::given() const {
    std::map<std::string, std::string> out;
    for (const auto& [path, v] : values_) {
        std::ostringstream os;
        os.precision(10);
        if (v.type == KeyType::Boolean) os << (v.flag ? "true" : "false");
        for (size_t k = 0; k < v.reals.size(); ++k)
            os << (k ? ", " : "") << v.reals[k];
        for (size_t k = 0; k < v.strings.size(); ++k)
            os << (k ? ", " : "") << v.strings[k];
        out[path] = os.str();
    }
    return out;
}

} // namespace abrade::core
