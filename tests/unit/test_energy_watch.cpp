// The energy watch's per-step finiteness check: any inf or NaN in any field of any
// element stops the run in that step, naming the first element and field; every
// finite value passes, the largest and the subnormal ones included.
#include "core/errors.hpp"
#include "mechanics/energy_watch.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

using namespace abrade;
using namespace abrade::mechanics;

namespace {

constexpr Index kCount = 37; // not a multiple of a vector's width

ElementState finite_state() {
    ElementState s;
    for (Index i = 0; i < kCount; ++i) {
        const double a = 1e-3 * static_cast<double>(i + 1);
        s.x.emplace_back(a, -a, 2 * a);
        s.v.emplace_back(-a, a, 0.5);
        s.w.emplace_back(a, 0.0, -a);
        s.f.emplace_back(0.0, -0.0, a);
        s.torque.emplace_back(a, a, a);
        s.mass.push_back(1.0);
        s.inertia.push_back(1.0);
        s.fixed.push_back(0);
    }
    return s;
}

// What check() throws for this state, or "" when it passes.
std::string watch_message(const ElementState& s) {
    EnergyWatch watch(1.0, 1e-6, 1e-9, CriticalStep{});
    const std::vector<Vec3> load(static_cast<std::size_t>(s.size()), Vec3::Zero());
    try {
        watch.check(5, 1e-6, false, s, load, nullptr);
    } catch (const NumericalError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(EnergyWatch, EveryFiniteValuePasses) {
    ElementState s = finite_state();
    s.x[3].x() = std::numeric_limits<double>::max();
    s.v[4].y() = -std::numeric_limits<double>::max();
    s.f[5].z() = std::numeric_limits<double>::denorm_min();
    s.torque[6].x() = std::numeric_limits<double>::min();
    EXPECT_EQ(watch_message(s), "");
}

TEST(EnergyWatch, AnyInfOrNanIsNamedByFieldAndElement) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Case {
        std::vector<Vec3> ElementState::*field;
        const char* name;
        Index element;
        int component;
        double value;
    };
    const Case cases[] = {
        {&ElementState::f, "force", 0, 0, nan},
        {&ElementState::torque, "torque", 12, 1, -inf},
        {&ElementState::x, "position", 36, 2, inf},
        {&ElementState::v, "velocity", 33, 0, -nan},
        {&ElementState::w, "angular velocity", 35, 2, nan},
    };
    for (const Case& c : cases) {
        ElementState s = finite_state();
        (s.*c.field)[static_cast<std::size_t>(c.element)][c.component] = c.value;
        const std::string m = watch_message(s);
        EXPECT_NE(m.find(std::string("non-finite ") + c.name + " ("), std::string::npos) << m;
        EXPECT_NE(m.find("of element " + std::to_string(c.element) + " "), std::string::npos) << m;
        EXPECT_NE(m.find("(step 5)"), std::string::npos) << m;
    }
}

TEST(EnergyWatch, TheFirstBadElementIsNamed) {
    ElementState s = finite_state();
    s.w[30].x() = std::numeric_limits<double>::infinity();
    s.f[20].y() = std::numeric_limits<double>::quiet_NaN();
    const std::string m = watch_message(s);
    EXPECT_NE(m.find("non-finite force ("), std::string::npos) << m;
    EXPECT_NE(m.find("of element 20 "), std::string::npos) << m;
}

// The deepest contact overlap: kept as the run's largest, quiet below half the limit,
// warned of once from there, and the run stopped at the limit with the pair named.
TEST(EnergyWatch, ADeepOverlapIsWarnedOfOnceThenStopsTheRun) {
    EnergyWatch watch(1.0, 1e-6, 1e-9, CriticalStep{});
    testing::internal::CaptureStderr();
    watch.note_depth(0.2, 3, -1, 10, 1e-8);
    watch.note_depth(0.1, 3, -1, 20, 2e-8);
    EXPECT_EQ(watch.contact_depth_max(), 0.2);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    testing::internal::CaptureStderr();
    watch.note_depth(0.6, 7, 9, 30, 3e-8);
    watch.note_depth(0.7, 7, 9, 40, 4e-8);
    const std::string warned = testing::internal::GetCapturedStderr();
    EXPECT_NE(warned.find("element 7 overlaps element 9 by 0.6 of the smaller radius"),
              std::string::npos)
        << warned;
    EXPECT_EQ(warned.find("0.7"), std::string::npos) << "warned twice:\n" << warned;
    EXPECT_EQ(watch.contact_depth_max(), 0.7);
    try {
        watch.note_depth(EnergyWatch::kDepthLimit, 12, -1, 50, 5e-8);
        ADD_FAILURE() << "an overlap of the whole radius passed";
    } catch (const NumericalError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("element 12 overlaps the workpiece by 1 of its radius"), std::string::npos)
            << m;
        EXPECT_NE(m.find("(step 50)"), std::string::npos) << m;
        EXPECT_NE(m.find("raise contact.stiffness"), std::string::npos) << m;
    }
}
