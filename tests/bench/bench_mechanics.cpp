// Beam kernel and whole mechanical step on the paper's bottom-zone body (a cap of
// the 300 um grain up to a pressure-surface radius of 106 um, ~4,800 elements),
// on one and two threads; the beam and contact kernels also on the whole half
// sphere. Prints beam updates and element-steps per second.
#include "core/packing.hpp"
#include "mechanics/integrator.hpp"
#include "mechanics/time_step.hpp"
#include "mechanics/wear_contacts.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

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
// The paper's whole half sphere (41,671 elements; about 45 s to pack): how the
// two-thread gain grows with the body (bench.sh runs it, CI's short pass does not).
const core::Body& half_sphere() {
    static const core::Body body = [] {
        core::PackingParams p;
        p.shape.kind = core::ShapeKind::HalfSphere;
        p.shape.radius = 150e-6;
        p.target_count = 41671;
        return core::pack(p);
    }();
    return body;
}
// Fastest of the repetitions, beside the median: on a shared VM a repetition can only
// be slowed by the neighbours, so the minimum is its least disturbed time (bench.sh
// prints the two-thread gain from both; when the host is busy for a whole run, both
// are disturbed alike).
double fastest(const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
}
} // namespace

static void beam_kernel(benchmark::State& state, const core::Body& b) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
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
    state.counters["share0"] = beams.thread_shares().before(1); // thread 0's, after adapting
    state.counters["beams"] = beams.size();
    state.counters["beam_updates_per_s"] = benchmark::Counter(updates, benchmark::Counter::kIsRate);
    state.counters["per_core"] = benchmark::Counter(updates / static_cast<double>(state.range(0)),
                                                    benchmark::Counter::kIsRate);
}

// A kernel on the bottom zone (NAME) and on the half sphere (NAMEHalfSphere), on one
// and two threads; the body is packed when the benchmark first runs.
static void on_both_bodies(const std::string& name,
                           void (*kernel)(benchmark::State&, const core::Body&)) {
    for (const auto& [suffix, body] : {std::pair{std::string(), &bottom_zone},
                                       std::pair{std::string("HalfSphere"), &half_sphere}})
        benchmark::RegisterBenchmark(
            (name + suffix).c_str(),
            [kernel, body = body](benchmark::State& state) { kernel(state, body()); })
            ->Arg(1)
            ->Arg(2)
            ->UseRealTime()
            ->ComputeStatistics("min", fastest);
}
const bool kBeamKernelRegistered = (on_both_bodies("BM_BeamKernel", beam_kernel), true);

static void mechanical_step(benchmark::State& state, Rotation rotation) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    const core::Body& b = bottom_zone();
    ElementState s = ElementState::at_rest(b.elements, 1.62e13);
    CohesiveBeams beams(b.beams, b.elements, BeamSection{});
    const Integrator verlet(s, {0.1 * critical_time_step(s, &beams, 1e6).dt, 0.0, rotation});
    for (auto& v : s.v)
        v = Vec3(1e-4, 0, 0);
    std::vector<Index> ranges;
    for (auto _ : state) { // the integrator follows the kernel's split, as a scene's step does
        beams.element_ranges(ranges);
        verlet.kick_drift(s, nullptr, &ranges);
        beams.add_forces(s);
        verlet.kick(s, &ranges);
    }
    const double steps = static_cast<double>(s.size()) * static_cast<double>(state.iterations());
    state.counters["threads"] = static_cast<double>(state.range(0));
    state.counters["elements"] = s.size();
    state.counters["element_steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
    state.counters["per_core"] = benchmark::Counter(steps / static_cast<double>(state.range(0)),
                                                    benchmark::Counter::kIsRate);
}
// The bonded step with each of run.rotation's turns (series: the default; exact: the
// default before 2026-12-18).
static void BM_MechanicalStep(benchmark::State& state) {
    mechanical_step(state, Rotation::Series);
}
static void BM_MechanicalStepExact(benchmark::State& state) {
    mechanical_step(state, Rotation::Exact);
}
BENCHMARK(BM_MechanicalStep)->Arg(1)->Arg(2)->UseRealTime()->ComputeStatistics("min", fastest);
BENCHMARK(BM_MechanicalStepExact)->Arg(1)->Arg(2)->UseRealTime()->ComputeStatistics("min", fastest);

// Contacts of the wear scene on the bottom-zone body: the plane, friction, pairs not
// bonded (through the neighbour list) and adhesion, as every wear step runs them.
static void contact_forces(benchmark::State& state, const core::Body& b) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    ElementState s = ElementState::at_rest(b.elements, 1.62e13);
    CohesiveBeams beams(b.beams, b.elements, BeamSection{});
    WearContacts contacts(b.elements.radius, ContactLaws::all());
    std::vector<unsigned char> third(static_cast<size_t>(s.size()), 0);
    for (Index i = 0; i < s.size(); i += 7)
        third[i] = 1;
    contacts.add_forces(s, third, &beams); // builds the list once
    for (auto _ : state) {
        contacts.add_forces(s, third, &beams);
        benchmark::DoNotOptimize(s.f.data());
    }
    const double n = static_cast<double>(s.size()) * static_cast<double>(state.iterations());
    state.counters["threads"] = static_cast<double>(state.range(0));
    state.counters["share0"] = contacts.thread_shares().before(1);
    state.counters["element_updates_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
    state.counters["per_core"] =
        benchmark::Counter(n / static_cast<double>(state.range(0)), benchmark::Counter::kIsRate);
}
const bool kContactForcesRegistered = (on_both_bodies("BM_ContactForces", contact_forces), true);

// The peer scene of scripts/peer_lammps.sh inside one process: the bottom-zone
// body's bonds left out, so every touching pair (16,006) is a contact, with the law
// of LAMMPS gran/hooke/history (pair_contact and pair_friction), the contact forces
// alone and the whole step (with the integrator), per touching pair.
static void BM_PairFrictionUnbonded(benchmark::State& state) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    // lanes: a block of pairs through the law eight at a time (AVX-512) or four
    // (AVX2); where the processor has no AVX-512 both run four.
    const bool wide_before = pair_friction_wide();
    const bool wide = set_pair_friction_wide(state.range(2) == 8);
    const core::Body& b = bottom_zone();
    ElementState s = ElementState::at_rest(b.elements, 1.62e13);
    s.drop_orientations(); // as a scene without beams holds none
    ContactLaws laws;
    laws.pairs = PairContact();
    laws.pair_friction = PairFriction();
    WearContacts contacts(b.elements.radius, laws);
    const std::vector<unsigned char> third(static_cast<size_t>(s.size()), 0);
    const Integrator verlet(s, {1e-4 * critical_time_step(s, nullptr, 1e6).dt, 0.0});
    contacts.set_time_step(verlet.settings().dt);
    contacts.add_forces(s, third, nullptr);
    const auto touching = static_cast<double>(contacts.touching_pairs(s, nullptr).size());
    // step 0: the contact forces alone; 1: the whole step, the integrator in its own
    // parallel regions; 2: the whole step in the kernel's one region (as a scene
    // without beams runs it).
    const bool whole = state.range(1) == 1;
    const bool fused = state.range(1) == 2;
    const WearContacts::RangeWork work{
        [&](Index from, Index to) { verlet.kick_drift_range(s, nullptr, from, to); },
        [&](Index from, Index to) { verlet.kick_range(s, from, to); }};
    std::vector<Index> ranges;
    for (auto _ : state) {
        if (fused) {
            contacts.add_forces(s, third, nullptr, &work);
        } else {
            contacts.element_ranges(ranges);
            if (whole) verlet.kick_drift(s, nullptr, &ranges);
            contacts.add_forces(s, third, nullptr);
            if (whole) verlet.kick(s, &ranges);
        }
        benchmark::DoNotOptimize(s.f.data());
    }
    const double n = touching * static_cast<double>(state.iterations());
    set_pair_friction_wide(wide_before);
    state.counters["threads"] = static_cast<double>(state.range(0));
    state.counters["touching"] = touching;
    state.counters["lanes"] = wide ? 8 : 4;
    state.counters["pair_updates_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PairFrictionUnbonded)
    ->ArgsProduct({{1, 2}, {0, 1, 2}, {4, 8}})
    ->ArgNames({"threads", "step", "lanes"})
    ->UseRealTime()
    ->ComputeStatistics("min", fastest);

// The neighbour-list rebuild (grid, sorted rows, the bond of every listed pair).
static void BM_ContactSearch(benchmark::State& state) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    const core::Body& b = bottom_zone();
    const double skin = 0.3 * 2.9e-6;
    for (auto _ : state) {
        auto list = core::build_neighbour_list(b.elements.position, b.elements.radius, skin);
        benchmark::DoNotOptimize(list.index.data());
    }
    state.counters["threads"] = static_cast<double>(state.range(0));
    state.counters["rebuilds_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["elements"] = b.elements.size();
}
BENCHMARK(BM_ContactSearch)->Arg(1)->Arg(2)->UseRealTime()->ComputeStatistics("min", fastest);

// Memory the mechanics hold per element and per beam, from the sizes of their arrays
// (element state, and the beam arrays of CohesiveBeams with its incidence).
static void BM_BytesPerElementAndBeam(benchmark::State& state) {
    const core::Body& b = bottom_zone();
    ElementState s = ElementState::at_rest(b.elements, 1.62e13);
    CohesiveBeams beams(b.beams, b.elements, BeamSection{});
    beams.add_forces(s); // the kernel's schedule is built at its first call
    for (auto _ : state)
        benchmark::DoNotOptimize(beams.size());
    // The body's own element arrays (radius, reference position) count too.
    const double per_element =
        static_cast<double>(s.memory_bytes() + b.elements.radius.size() * sizeof(double) +
                            b.elements.position.size() * sizeof(Vec3)) /
        static_cast<double>(s.size());
    const double per_beam =
        static_cast<double>(beams.memory_bytes()) / static_cast<double>(beams.size());
    state.counters["bytes_per_element"] = per_element;
    state.counters["bytes_per_beam"] = per_beam;
    state.counters["elements"] = s.size();
    state.counters["beams"] = beams.size();
}
BENCHMARK(BM_BytesPerElementAndBeam)->Iterations(1);

BENCHMARK_MAIN();
