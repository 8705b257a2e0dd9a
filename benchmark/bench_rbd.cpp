// Timings of the rigid-body algorithms on both robots (Google Benchmark; never part of ctest).
// Run: build/benchmark/bench_rbd   (see docs/benchmarks.md). Reference: Pinocchio 4 on the Aliengo,
// these machines: RNEA 1.6 us, CRBA 0.8 us, RNEA derivatives 6.4 us (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <random>

#include "common/rbd/algorithms.hpp"
#include "common/rbd/lie.hpp"

namespace {
using namespace concord::rbd;

struct Fixture {
  explicit Fixture(const char* file)
      : model(build_model(std::string(CONCORD_MODELS_DIR) + "/" + file)), data(model) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    q = model.neutral();
    q.segment<4>(3) = Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized();
    for (std::size_t i = 1; i < model.bodies.size(); ++i) {
      const Body& b = model.bodies[i];
      q[b.idx_q] = 0.5 * (std::max(b.lower, -3.0) + std::min(b.upper, 3.0));
    }
    v = VectorX::NullaryExpr(model.nv, [&] { return u(rng); });
    a = VectorX::NullaryExpr(model.nv, [&] { return u(rng); });
    for (const char* foot : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) {
      forces.push_back({model.frame_id(foot), Vector3(u(rng), u(rng), 60.0)});
    }
  }
  Model model;
  Data data;
  VectorX q, v, a;
  std::vector<PointForce> forces;
};

template <typename F>
void run(benchmark::State& state, const char* file, F f) {
  Fixture fx(file);
  for (auto _ : state) {
    f(fx);
    benchmark::ClobberMemory();
  }
  state.counters["nv"] = fx.model.nv;
}

void BM_Crba(benchmark::State& s, const char* file) {
  run(s, file, [](Fixture& fx) { benchmark::DoNotOptimize(crba(fx.model, fx.data, fx.q).data()); });
}
void BM_NonlinearEffects(benchmark::State& s, const char* file) {
  run(s, file, [](Fixture& fx) {
    benchmark::DoNotOptimize(nonlinear_effects(fx.model, fx.data, fx.q, fx.v).data());
  });
}
void BM_Rnea(benchmark::State& s, const char* file) {
  run(s, file, [](Fixture& fx) {
    benchmark::DoNotOptimize(rnea(fx.model, fx.data, fx.q, fx.v, fx.a).data());
  });
}
void BM_RneaWithContacts(benchmark::State& s, const char* file) {
  run(s, file, [](Fixture& fx) {
    benchmark::DoNotOptimize(rnea(fx.model, fx.data, fx.q, fx.v, fx.a, fx.forces).data());
  });
}
void BM_RneaDerivatives(benchmark::State& s, const char* file) {
  run(s, file, [](Fixture& fx) {
    rnea_derivatives(fx.model, fx.data, fx.q, fx.v, fx.a, fx.forces);
    benchmark::DoNotOptimize(fx.data.dtau_dq.data());
  });
}

}  // namespace

#define CONCORD_BENCH(fn)                         \
  BENCHMARK_CAPTURE(fn, aliengo, "aliengo.urdf"); \
  BENCHMARK_CAPTURE(fn, aliengo_z1, "aliengo_z1.urdf")

CONCORD_BENCH(BM_Crba);
CONCORD_BENCH(BM_NonlinearEffects);
CONCORD_BENCH(BM_Rnea);
CONCORD_BENCH(BM_RneaWithContacts);
CONCORD_BENCH(BM_RneaDerivatives);

BENCHMARK_MAIN();
