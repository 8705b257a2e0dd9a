#include "solver/admm_terms.hpp"

#include "solver/ocp.hpp"

namespace concord::solver {
namespace {

/// All three ADMM terms as one selection residual per stage: [consensus (6, k >= 1); wrench
/// (nw, k < N); proximal (the stage's variables)].
class AdmmCost final : public CostTerm {
 public:
  explicit AdmmCost(const OcpProblem& p) {
    const int N = p.num_stages();
    terms_.z.assign(N + 1, rbd::Vector6::Zero());
    terms_.y.assign(N + 1, rbd::Vector6::Zero());
    terms_.wrench.assign(N, rbd::Vector6::Zero());
    terms_.x_prev.setZero(p.num_variables());
  }
  AdmmTerms& terms() { return terms_; }
  std::string name() const override { return "admm"; }
  bool selection() const override { return true; }
  int dimension(const OcpProblem& p, int k) const override {
    return consensus(k) + wrench(p, k) + stage_variables(p, k);
  }
  double weight(const OcpProblem& p, int k, int i) const override {
    if (i < consensus(k)) return terms_.rho * terms_.twist_weight[i];
    i -= consensus(k);
    return i < wrench(p, k) ? terms_.wrench_weight : terms_.sigma;
  }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    const OcpProblem& p = s.problem;
    const int k = s.k;
    int row = 0;
    auto add = [&](int index, double target) {
      out.r[row] = s.x[index] - target;
      if (derivatives) out.index[row] = index;
      ++row;
    };
    for (int d = 0; d < consensus(k); ++d) add(p.idx_v(k) + d, terms_.z[k][d] - terms_.y[k][d]);
    for (int d = 0; d < wrench(p, k); ++d) add(p.idx_wrench(k) + d, terms_.wrench[k][d]);
    for (int i = 0; i < stage_variables(p, k); ++i)
      add(p.idx_v(k) + i, terms_.x_prev[p.idx_v(k) + i]);
  }

 private:
  static int consensus(int k) { return k >= 1 ? 6 : 0; }
  static int wrench(const OcpProblem& p, int k) {
    return p.has_interface() && k < p.num_stages() ? 6 : 0;
  }
  static int stage_variables(const OcpProblem& p, int k) {
    return k < p.num_stages() ? p.stage_size() : p.num_variables() - p.idx_v(k);
  }
  AdmmTerms terms_;
};

}  // namespace

AdmmTerms& add_admm_terms(OcpProblem& p) {
  for (int t = 0; t < p.num_cost_terms(); ++t) {
    if (auto* admm = dynamic_cast<AdmmCost*>(&p.cost_term(t))) return admm->terms();
  }
  auto term = std::make_unique<AdmmCost>(p);
  AdmmTerms& terms = term->terms();
  p.add_cost(std::move(term));
  return terms;
}

}  // namespace concord::solver
