// Packing speed: the paper's half sphere of 41,671 elements, and smaller bodies.
#include "core/packing.hpp"

#include <benchmark/benchmark.h>

using namespace abrade::core;

static void BM_PackHalfSphere(benchmark::State& state) {
    PackingParams p;
    p.shape.kind = ShapeKind::HalfSphere;
    p.shape.radius = 150e-6;
    p.target_count = static_cast<abrade::Index>(state.range(0));
    Body b;
    for (auto _ : state) {
        b = pack(p);
        benchmark::DoNotOptimize(b.elements.position.data());
    }
    state.counters["elements"] = static_cast<double>(b.elements.size());
    state.counters["iterations"] = b.report.iterations;
    state.counters["fraction_net"] = b.report.packing_fraction_net;
    state.counters["element_iters_per_s"] = benchmark::Counter(
        static_cast<double>(b.elements.size()) * b.report.iterations, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PackHalfSphere)
    ->Arg(5448)
    ->Arg(41671)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

BENCHMARK_MAIN();
