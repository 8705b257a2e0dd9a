// The solver's per-iteration path allocates nothing: after the first evaluation, evaluating the
// OCP at a new point (model, derivatives, constraints, Jacobian, Hessian, costs) makes no heap
// allocation. This program counts every operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "ocp_fixtures.hpp"
#include "solver/admm_terms.hpp"
#include "solver/warm_start.hpp"

namespace {
std::atomic<long> g_allocations{0};
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }

namespace concord::solver {
namespace {

TEST(OcpAllocation, EvaluateAllocatesNothingAfterTheFirstCall) {
  for (const char* file : {"aliengo.yaml", "aliengo_z1.yaml"}) {
    const auto cfg = config::load(std::string(CONCORD_CONFIG_DIR) + "/" + file);
    for (const char* name : {"whole", "front"}) {
      OcpProblem p(cfg, name);
      VectorX q, v;
      testing::standing_state(p, q, v);
      p.set_initial_state(q, v);
      p.set_reference(testing::standing_reference(p, {0, 3}, 2, 9));
      add_admm_terms(p).rho = 1.0;
      VectorX x = initial_guess(p, {});
      p.evaluate(x.data());
      p.evaluate_values(x.data());
      x.array() += 0.01;
      long before = g_allocations.load();
      p.evaluate(x.data());
      EXPECT_EQ(g_allocations.load() - before, 0) << file << " " << name;
      x.array() += 0.01;  // a trial point: values alone
      before = g_allocations.load();
      p.evaluate_values(x.data());
      EXPECT_EQ(g_allocations.load() - before, 0) << file << " " << name << " (values)";
    }
  }
}

}  // namespace
}  // namespace concord::solver
