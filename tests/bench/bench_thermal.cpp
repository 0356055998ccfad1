// CVODE against explicit Euler at its stability limit on the paper's quasi-2D
// thermal case (disk 350 um, slab 18 um, WFA flux over 35 um, 0.2 ms), both
// measured against a tight CVODE reference (rtol 1e-9): time and error.
#include "core/packing.hpp"
#include "thermal/cvode_solver.hpp"
#include "thermal/explicit_solver.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

using namespace abrade;
using namespace abrade::thermal;

namespace {
constexpr double kEnd = 2e-4, kT0 = 293.15;

struct Scene {
    core::Body body;
    std::unique_ptr<ThermalNetwork> net;
    std::vector<double> reference;
};

const Scene& scene() {
    static const Scene s = [] {
        Scene out;
        core::PackingParams p;
        p.shape.kind = core::ShapeKind::Disk;
        p.shape.radius = 175e-6;
        p.shape.height = 18e-6;
        p.radius_mean = 3e-6;
        out.body = core::pack(p);
        out.net = std::make_unique<ThermalNetwork>(out.body, Material{}, 0.9430);
        const auto rim = exposed_area(out.body, {"rim"});
        std::vector<double> area(rim.size(), 0.0);
        std::vector<Index> heated;
        double sum = 0;
        for (Index i = 0; i < out.body.elements.size(); ++i)
            if (rim[i] > 0 && std::abs(out.body.elements.position[i].x()) <= 17.5e-6 &&
                out.body.elements.position[i].z() < 100e-6) {
                heated.push_back(i);
                sum += std::pow(out.body.elements.radius[i], 2);
            }
        for (const Index i : heated)
            area[i] = 35e-6 * 18e-6 * std::pow(out.body.elements.radius[i], 2) / sum;
        out.net->set_flux(384.3e6, area);
        out.net->set_convection(1e4, kT0, exposed_area(out.body, {"rim"}, heated));
        CvodeSolver ref(*out.net, std::vector<double>(rim.size(), kT0), 0.0,
                        {1e-9, 1e-9, 10000000});
        ref.advance(kEnd);
        out.reference = ref.temperatures();
        return out;
    }();
    return s;
}

double max_error(const std::vector<double>& t) {
    const auto& ref = scene().reference;
    double e = 0, rise = 0;
    for (size_t i = 0; i < t.size(); ++i) {
        e = std::max(e, std::abs(t[i] - ref[i]));
        rise = std::max(rise, ref[i] - kT0);
    }
    return e / rise; // relative to the peak rise
}
} // namespace

static void BM_Cvode(benchmark::State& state) {
    const Scene& s = scene();
    const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
    std::vector<double> t;
    SolverStats st;
    for (auto _ : state) {
        CvodeSolver cv(*s.net, std::vector<double>(s.reference.size(), kT0), 0.0,
                       {rtol, rtol, 1000000});
        cv.advance(kEnd);
        t = cv.temperatures();
        st = cv.stats();
    }
    state.counters["rtol"] = rtol;
    state.counters["steps"] = static_cast<double>(st.steps);
    state.counters["rhs_evals"] = static_cast<double>(st.rhs_evals);
    state.counters["max_error_rel"] = max_error(t);
}
BENCHMARK(BM_Cvode)->DenseRange(3, 7, 2)->Unit(benchmark::kMillisecond)->Iterations(1);

static void BM_ExplicitEulerAtLimit(benchmark::State& state) {
    const Scene& s = scene();
    std::vector<double> t0(s.reference.size(), kT0);
    // The limit shrinks as K falls with heating less than c_p grows; take it at T0,
    // times 0.9 for margin.
    const double dt = 0.9 * s.net->explicit_limit(t0.data());
    std::vector<double> t;
    long steps = 0;
    for (auto _ : state) {
        t = t0;
        steps = explicit_euler(*s.net, t, 0.0, kEnd, dt);
    }
    state.counters["dt"] = dt;
    state.counters["steps"] = static_cast<double>(steps);
    state.counters["max_error_rel"] = max_error(t);
}
BENCHMARK(BM_ExplicitEulerAtLimit)->Unit(benchmark::kMillisecond)->Iterations(1);

// The conduction right-hand side (every beam's conductance at its mean temperature,
// the sources and losses): what CVODE and explicit stepping both pay per evaluation.
static void BM_ConductionRhs(benchmark::State& state) {
    const Scene& s = scene();
    std::vector<double> t(s.reference), rate(t.size());
    for (auto _ : state) {
        s.net->rhs(t.data(), rate.data());
        benchmark::DoNotOptimize(rate.data());
    }
    const double n = static_cast<double>(t.size()) * static_cast<double>(state.iterations());
    state.counters["elements"] = static_cast<double>(t.size());
    state.counters["element_evals_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ConductionRhs);

// One coupling interval of the wear scene: 10 mechanical steps of 0.53 us, then
// CVODE over it after a restart of its history (rtol 1e-5), as the coupled run does.
static void BM_CvodeInterval(benchmark::State& state) {
    const Scene& s = scene();
    CvodeSolver cv(*s.net, s.reference, 0.0, {1e-5, 1e-3, 100000});
    double t = 0.0;
    for (auto _ : state) {
        t += 10 * 0.53e-6;
        cv.advance(t);
        cv.reinit();
    }
    const auto st = cv.stats();
    state.counters["cvode_steps_per_interval"] =
        static_cast<double>(st.steps) / static_cast<double>(state.iterations());
    state.counters["rhs_per_interval"] =
        static_cast<double>(st.rhs_evals) / static_cast<double>(state.iterations());
    state.counters["intervals_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CvodeInterval)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
