#pragma once
// A validated case file. Loading parses the TOML, refuses unknown keys, wrong
// types and values out of range (InputError with file:line), and applies
// `--set key=value` overrides, which are validated the same way.
#include "core/case_keys.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace abrade::core {

class CaseFile {
  public:
    struct Value {
        KeyType type;
        std::vector<double> reals;        ///< Real, Integer (one item) and RealList
        std::vector<std::string> strings; ///< String (one item) and StringList
        bool flag = false;
        int line = 0;
        std::string source; ///< file name, or "--set"
    };

    static CaseFile load(const std::filesystem::path& file,
                         const std::vector<std::string>& overrides = {});
    static CaseFile from_string(const std::string& text, const std::string& name = "<string>",
                                const std::vector<std::string>& overrides = {});

    bool has(const std::string& path) const { return values_.count(path) > 0; }
    double real(const std::string& path) const;
    long integer(const std::string& path) const;
    bool boolean(const std::string& path) const;
    std::string string(const std::string& path) const;
    std::vector<double> reals(const std::string& path) const;
    std::vector<std::string> strings(const std::string& path) const;
    std::optional<double> real_if(const std::string& path) const;

    /// Throws InputError pointing at the key's line (or at the file if absent).
    [[noreturn]] void fail(const std::string& path, const std::string& what) const;
    int line(const std::string& path) const;
    const std::string& file() const { return file_; }
    /// Folder of the case file; relative paths in the case are relative to it.
    const std::filesystem::path& dir() const { return dir_; }
    /// Names of the named tables given under table ([set.clamp] -> "clamp"), sorted.
    std::vector<std::string> names(const std::string& table) const;
    /// First line of a named table's keys (0 when none came from the file).
    int table_line(const std::string& table) const;
    /// Every key given explicitly, with its value as text (for summary.json).
    std::map<std::string, std::string> given() const;

  private:
    void apply(const std::string& text, const std::string& source, bool is_override);
    const Value& value_or_default(const std::string& path, KeyType want) const;

    std::string file_;
    std::filesystem::path dir_;
    std::map<std::string, Value> values_;
    mutable std::map<std::string, Value> defaults_;
};

} // namespace abrade::core
