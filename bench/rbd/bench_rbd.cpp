// ns per step of the body integrators and of the generic ODE steppers.
// Run: build/bench/rbd/rbd_bench --benchmark_min_time=0.5
#include "vtank/rbd/body_integrators.hpp"
#include "vtank/rbd/predictor_corrector.hpp"
#include "vtank/rbd/standard_loads.hpp"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace vtank;
using namespace vtank::rbd;

// Submerged box with added mass, weight, buoyancy above the CG and linear damping.
RigidBody analytic_body() {
  MassProperties mp = MassProperties::box(1000.0, 4.0, 1.0, 1.0, Vec3(0.1, 0.0, -0.05));
  mp.added_mass.diagonal() << 50.0, 900.0, 900.0, 10.0, 1200.0, 1200.0;
  RigidBody body(mp);
  body.loads().add(std::make_unique<Gravity>(mp.mass, mp.cg));
  body.loads().add(std::make_unique<Buoyancy>(1.0, Vec3(0.1, 0.0, 0.1)));
  Mat6 d = Mat6::Zero();
  d.diagonal() << 100.0, 800.0, 800.0, 50.0, 900.0, 900.0;
  body.loads().add(std::make_unique<LinearDamping>(d));
  return body;
}

BodyState moving() {
  BodyState s;
  s.pose.orientation = quaternion_from_euler({0.1, 0.05, 0.3});
  s.velocity << 2.0, 0.1, -0.05, 0.02, 0.03, 0.1;
  return s;
}

void BM_BodyRk4Step(benchmark::State &state) {
  const RigidBody body = analytic_body();
  BodyRk4 rk(body);
  rk.reset(0.0, moving());
  long n = 0;
  for (auto _ : state) {
    if (++n % 10000 == 0) // restart: damping must not drive the state into denormals
      rk.reset(0.0, moving());
    rk.step(1e-3);
    benchmark::DoNotOptimize(rk.y());
  }
  state.counters["evaluations/step"] = 4;
}
BENCHMARK(BM_BodyRk4Step);

// Floor: free body without added mass or CG offset, gravity only.
void BM_BodyRk4StepGravityOnly(benchmark::State &state) {
  const MassProperties mp = MassProperties::box(1000.0, 4.0, 1.0, 1.0);
  RigidBody body(mp);
  body.loads().add(std::make_unique<Gravity>(mp.mass, mp.cg));
  BodyRk4 rk(body);
  rk.reset(0.0, moving());
  for (auto _ : state) {
    rk.step(1e-3);
    benchmark::DoNotOptimize(rk.y());
  }
}
BENCHMARK(BM_BodyRk4StepGravityOnly);

void BM_BodyDopri5Step(benchmark::State &state) {
  const RigidBody body = analytic_body();
  AdaptiveOptions options;
  options.rtol = 1e-8;
  BodyDopri5 dp(body, options);
  dp.reset(0.0, moving());
  double t_end = 0.0;
  for (auto _ : state) {
    if (t_end >= 200.0) {
      t_end = 0.0;
      dp.reset(0.0, moving());
    }
    t_end += 1.0;
    while (dp.step(t_end)) {
    }
    benchmark::DoNotOptimize(dp.y());
  }
  state.counters["steps"] =
      benchmark::Counter(static_cast<double>(dp.n_steps()), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_BodyDopri5Step);

void BM_PredictorCorrectorStep(benchmark::State &state) {
  const RigidBody body = analytic_body();
  PredictorCorrector pc(body);
  pc.reset(0.0, moving());
  long n = 0;
  for (auto _ : state) {
    if (++n % 10000 == 0)
      pc.reset(0.0, moving());
    pc.predict(1e-3);
    pc.correct();
    pc.correct();
    pc.accept();
    benchmark::DoNotOptimize(pc.state());
  }
}
BENCHMARK(BM_PredictorCorrectorStep);

void BM_OdeRk4Fixed12(benchmark::State &state) {
  using S = Eigen::Matrix<double, 12, 1>;
  // Six undamped oscillators (a decaying state would end in denormals and time those).
  Eigen::Matrix<double, 12, 12> a = Eigen::Matrix<double, 12, 12>::Zero();
  a.topRightCorner<6, 6>() = Eigen::Matrix<double, 6, 6>::Identity();
  a.bottomLeftCorner<6, 6>() = -Eigen::Matrix<double, 6, 6>::Identity();
  auto rk = make_runge_kutta4<S>([&a](double, const S &y, S &dydt) { dydt.noalias() = a * y; });
  rk.reset(0.0, S::Ones());
  for (auto _ : state) {
    rk.step(1e-3);
    benchmark::DoNotOptimize(rk.y());
  }
}
BENCHMARK(BM_OdeRk4Fixed12);

} // namespace

BENCHMARK_MAIN();
