// libFuzzer target for the case reader: any bytes either give a case file whose
// every key reads back by its registered type, or an InputError. Anything else
// (another exception, a crash, a sanitizer report) is a bug.
#include "core/case_file.hpp"
#include "core/errors.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using abrade::core::KeyType;
    const std::string text(reinterpret_cast<const char*>(data), size);
    // The first line, when it starts with "#set ", is an override (--set key=value).
    std::vector<std::string> overrides;
    if (text.rfind("#set ", 0) == 0) overrides.push_back(text.substr(5, text.find('\n') - 5));
    try {
        const auto c = abrade::core::CaseFile::from_string(text, "fuzz.toml", overrides);
        for (const auto& k : abrade::core::case_keys()) {
            try {
                switch (k.type) {
                case KeyType::Real:
                    if (c.has(k.path) || !k.default_value.empty()) (void)c.real(k.path);
                    break;
                case KeyType::Integer:
                    (void)c.integer(k.path);
                    break;
                case KeyType::Boolean:
                    (void)c.boolean(k.path);
                    break;
                case KeyType::String:
                    (void)c.string(k.path);
                    break;
                case KeyType::RealList:
                    (void)c.reals(k.path);
                    break;
                case KeyType::StringList:
                    (void)c.strings(k.path);
                    break;
                }
            } catch (const abrade::InputError&) {
                // a key with no default that the case did not give
            }
        }
        (void)c.given();
    } catch (const abrade::InputError&) {
        // the expected answer to bad input
    }
    return 0;
}
