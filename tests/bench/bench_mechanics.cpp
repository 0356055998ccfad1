// Beam kernel and whole mechanical step on the paper's bottom-zone body (a cap of
// the 300 um grain up to a pressure-surface radius of 106 um, ~4,800 elements),
// on one and two threads. Prints beam updates and element-steps per second.
#include "core/packing.hpp"
#include "mechanics/integrator.hpp"
#include "mechanics/time_step.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

using namespace abrade;
using namespace abrade::mechanics;

namespace {
const core::Body& bottom_zone() {
    static const core::Body body = [] {
        core::PackingParams p;
        p.shape.kind = core::ShapeKind::Cap;
        p.shape.radius = 150e-6;
        p.shape.height = 150e-6 - std::sqrt(150e-6 * 150e-6 - 106e-6 * 106e-6);
        p.radius_mean = 2.9003e-6;
        return core::pack(p);
    }();
    return body;
}
} // namespace

static void BM_BeamKernel(benchmark::State& state) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    const core::Body& b = bottom_zone();
    ElementState s = ElementState::at_rest(b.elements, 1.62e13);
    for (Index i = 0; i < s.size(); ++i)
        s.x[i] += 1e-9 * Vec3(std::sin(i), std::cos(i), 0.0);
    CohesiveBeams beams(b.beams, b.elements, BeamSection{});
    for (auto _ : state) {
        beams.add_forces(s);
        benchmark::DoNotOptimize(s.f.data());
    }
    const double updates =
        static_cast<double>(beams.size()) * static_cast<double>(state.iterations());
    state.counters["threads"] = static_cast<double>(state.range(0));
    state.counters["beams"] = beams.size();
    state.counters["beam_updates_per_s"] = benchmark::Counter(updates, benchmark::Counter::kIsRate);
    state.counters["per_core"] = benchmark::Counter(updates / static_cast<double>(state.range(0)),
                                                    benchmark::Counter::kIsRate);
    state.counters["bytes_per_beam"] =
        sizeof(Index) * 2 + sizeof(double) * 11 + sizeof(Vec3) * 5 + sizeof(Quat) + 1;
}
BENCHMARK(BM_BeamKernel)->Arg(1)->Arg(2)->UseRealTime();

static void BM_MechanicalStep(benchmark::State& state) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    const core::Body& b = bottom_zone();
    ElementState s = ElementState::at_rest(b.elements, 1.62e13);
    CohesiveBeams beams(b.beams, b.elements, BeamSection{});
    const IntegratorSettings settings{0.1 * critical_time_step(s, &beams, 1e6).dt, 0.0};
    for (auto& v : s.v)
        v = Vec3(1e-4, 0, 0);
    for (auto _ : state) {
        kick_drift(s, settings);
        for (auto& f : s.f)
            f.setZero();
        for (auto& t : s.torque)
            t.setZero();
        beams.add_forces(s);
        kick(s, settings);
    }
    const double steps = static_cast<double>(s.size()) * static_cast<double>(state.iterations());
    state.counters["threads"] = static_cast<double>(state.range(0));
    state.counters["elements"] = s.size();
    state.counters["element_steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
    state.counters["per_core"] = benchmark::Counter(steps / static_cast<double>(state.range(0)),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MechanicalStep)->Arg(1)->Arg(2)->UseRealTime();

BENCHMARK_MAIN();
