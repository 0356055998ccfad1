#include "core/case_file.hpp"
#include "core/errors.hpp"

#include <gtest/gtest.h>

using abrade::InputError;
using abrade::core::CaseFile;

namespace {
// The message of the InputError that text raises, or "" if it loads.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        CaseFile::from_string(text, "case.toml", overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(CaseFile, ReadsValuesAndDefaults) {
    const auto c = CaseFile::from_string("[body]\nshape = \"cap\"\ndiameter = 2e-4\n", "c.toml");
    EXPECT_EQ(c.string("body.shape"), "cap");
    EXPECT_DOUBLE_EQ(c.real("body.diameter"), 2e-4);
    EXPECT_DOUBLE_EQ(c.real("body.dispersion"), 0.25); // default
    EXPECT_EQ(c.integer("body.seed"), 1);
    EXPECT_EQ(c.line("body.diameter"), 3);
}

TEST(CaseFile, AcceptsUnitSuffixes) {
    const auto c =
        CaseFile::from_string("[body]\ndiameter = \"300 um\"\nelement_radius = \"3 um\"\n");
    EXPECT_NEAR(c.real("body.diameter"), 300e-6, 1e-18);
    EXPECT_NEAR(c.real("body.element_radius"), 3e-6, 1e-20);
}

TEST(CaseFile, IntegerWhereRealExpectedIsFine) {
    const auto c = CaseFile::from_string("[body]\npacking_fraction = 0.6\nseed = 7\n");
    EXPECT_EQ(c.integer("body.seed"), 7);
}

TEST(CaseFile, RefusesUnknownKeyWithLineAndValidKeys) {
    const std::string e = error_of("[body]\nshape = \"box\"\nradis = 3\n");
    EXPECT_NE(e.find("case.toml:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown key 'body.radis'"), std::string::npos) << e;
    EXPECT_NE(e.find("element_radius"), std::string::npos) << e;
}

TEST(CaseFile, RefusesUnknownTable) {
    const std::string e = error_of("[bodyy]\nshape = \"box\"\n");
    EXPECT_NE(e.find("case.toml:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown table [bodyy]"), std::string::npos) << e;
}

TEST(CaseFile, RefusesWrongType) {
    const std::string e = error_of("[body]\n\ndispersion = \"wide\"\n");
    EXPECT_NE(e.find("case.toml:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(CaseFile, RefusesOutOfRange) {
    EXPECT_NE(error_of("[body]\ndispersion = 1.0\n").find("out of range"), std::string::npos);
    EXPECT_NE(error_of("[body]\nelement_radius = -3e-6\n").find("out of range"), std::string::npos);
    EXPECT_EQ(error_of("[body]\ndispersion = 0.99\n"), "");
}

TEST(CaseFile, RefusesUnknownChoice) {
    const std::string e = error_of("[body]\nshape = \"cube\"\n");
    EXPECT_NE(e.find("expected one of: box, cap, cylinder, disk, half_sphere, sphere"),
              std::string::npos)
        << e;
}

TEST(CaseFile, RefusesWrongUnit) {
    const std::string e = error_of("[body]\ndiameter = \"300 ms\"\n");
    EXPECT_NE(e.find("m, mm, um, nm"), std::string::npos) << e;
}

TEST(CaseFile, ReportsSyntaxErrorLine) {
    const std::string e = error_of("[body]\nshape = \"box\"\ndiameter = = 3\n");
    EXPECT_NE(e.find("case.toml:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("syntax"), std::string::npos) << e;
}

TEST(CaseFile, OverridesAreValidatedToo) {
    const auto c =
        CaseFile::from_string("[body]\nseed = 1\n", "c.toml", {"body.seed=5", "body.shape=box"});
    EXPECT_EQ(c.integer("body.seed"), 5);
    EXPECT_EQ(c.string("body.shape"), "box");
    EXPECT_NE(error_of("", {"body.sead=5"}).find("unknown key"), std::string::npos);
    EXPECT_NE(error_of("", {"body.dispersion=2"}).find("out of range"), std::string::npos);
    EXPECT_NE(error_of("", {"novalue"}).find("key=value"), std::string::npos);
}

TEST(CaseFile, MissingRequiredKeyNamesIt) {
    const auto c = CaseFile::from_string("", "c.toml");
    try {
        (void)c.real("body.element_radius");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing key 'body.element_radius'"),
                  std::string::npos);
    }
}
