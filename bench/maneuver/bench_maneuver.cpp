// Benchmarks of the maneuvering simulator on the bundled KVLCC2 L7 ship file.
//   bench_maneuver --benchmark_filter=Turning   one 35 deg turning circle to 720 deg
//   bench_maneuver --benchmark_filter=Sweep     sweep throughput (maneuvers/s) on 1 and 2 threads
#include "vtank/core/config/document.hpp"
#include "vtank/core/units.hpp"
#include "vtank/maneuver/ship_schema.hpp"
#include "vtank/maneuver/sweep.hpp"
#include "vtank/maneuver/turning_circle.hpp"
#include "vtank/maneuver/zigzag.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>

namespace {

using namespace vtank::maneuver;
using vtank::units::deg_to_rad;

const Ship &kvlcc2() {
  static const Ship ship = [] {
    const auto doc = vtank::config::Document::parse_file(std::string(VTANK_SOURCE_DIR) +
                                                         "/data/ships/kvlcc2_l7.toml");
    return build_ship(ship_schema().parse(doc.root().table("ship")));
  }();
  return ship;
}

TurningCircle turning_720() {
  TurningCircleParams p;
  p.common.name = "turning_35_starboard";
  p.heading_change = deg_to_rad(720.0);
  return TurningCircle(p);
}

// Default tolerances (rtol = atol = 1e-9): metrics within 1e-4 L of the 1e-11 solution (test
// Turning.MetricsConvergeWithTolerance). No time series, as in sweeps.
void BM_Turning35To720(benchmark::State &state) {
  const TurningCircle m = turning_720();
  SimulationOptions opt;
  opt.timeseries = state.range(0) != 0;
  double td = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const auto r = m.run(kvlcc2(), opt);
    td = r.metric("tactical_diameter_L");
    steps = r.n_steps;
    benchmark::DoNotOptimize(td);
  }
  state.counters["tactical_diameter_L"] = td;
  state.counters["steps"] = double(steps);
}
BENCHMARK(BM_Turning35To720)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Zigzag10(benchmark::State &state) {
  ZigzagParams p;
  p.common.name = "zz";
  const Zigzag m(p);
  SimulationOptions opt;
  opt.timeseries = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.run(kvlcc2(), opt).metrics.size());
  }
}
BENCHMARK(BM_Zigzag10)->Unit(benchmark::kMicrosecond);

std::string label(const char *prefix, int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%d", prefix, i);
  return buf;
}

// A sweep of 200 turning circles (rudder 5..35 deg, both sides, to 540 deg) and zigzags.
void BM_Sweep(benchmark::State &state) {
  auto ship = std::make_shared<const Ship>(kvlcc2());
  std::vector<SweepVariant> variants;
  for (int i = 0; i < 100; ++i) {
    TurningCircleParams p;
    p.common.name = "t";
    p.rudder_angle = deg_to_rad(5.0 + 0.3 * i);
    p.side = i % 2 ? "port" : "starboard";
    variants.push_back({label("t", i), ship, std::make_shared<TurningCircle>(p), std::nullopt});
    ZigzagParams z;
    z.common.name = "z";
    z.rudder_angle = deg_to_rad(5.0 + 0.2 * i);
    variants.push_back({label("z", i), ship, std::make_shared<Zigzag>(z), std::nullopt});
  }
  const auto threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(run_sweep(variants, {}, threads).rows.size());
  }
  state.counters["maneuvers_per_s"] =
      benchmark::Counter(double(variants.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Sweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
