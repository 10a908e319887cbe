// CQL's penalty (agent.cql_weight, agent.cql_actions; SAC): each critic's loss adds
// w * mean_i [logsumexp_k Q(s_i, u_ik) - Q(s_i, a_i)], u_ik ~ U(-1, 1)^A, k < K = cql_actions:
// the conservative penalty of Kumar et al. (2020) with uniformly drawn actions only. It pushes
// the critics down at actions the replay holds none of.
#include <torch/torch.h>

#include <algorithm>

#include "flat_update.h"
#include "loss_terms.h"
#include "losses.h"

namespace sacher::agents {

namespace {

class CqlPenalty final : public CriticTerm {
 public:
  CqlPenalty(double weight, int actions) : weight_(static_cast<float>(weight)), k_(actions) {}
  double UpdateStats::*stat() const override { return &UpdateStats::cql_penalty; }

  void prepare(const CriticStep& step) override {
    const int64_t rows = k_ * step.rows;
    sampled_ = torch::zeros({rows, step.action_dim}, torch::kFloat32);
    inputs_.assign(static_cast<size_t>(rows * (step.state_dim + step.action_dim)), 0.0f);
    step.critics->prepare(ws_, rows);
  }

  double add(const CriticStep& step, int critic, const float* q, float* dq) override {
    const int64_t B = step.rows, D = step.state_dim, A = step.action_dim, C = D + A;
    if (critic == 0) {
      // The K sampled actions of this update, [K * B, A] (row k * B + i: state i, action
      // u_ik), drawn once for all critics, and their critic inputs [K * B, C].
      sampled_.uniform_(-1.0, 1.0, *step.generator);
      const float* u = sampled_.data_ptr<float>();
      for (int64_t r = 0; r < k_ * B; ++r) {
        std::copy_n(step.inputs + (r % B) * C, D, inputs_.data() + r * C);
        std::copy_n(u + r * A, A, inputs_.data() + r * C + D);
      }
    }
    // The data term -w mean_i Q(s_i, a_i), at the batch rows.
    const float inv_b = 1.0f / static_cast<float>(B);
    for (int64_t i = 0; i < B; ++i) dq[i] -= weight_ * inv_b;
    // The log-sum-exp at the sampled actions, through the critic's own pass on them.
    step.critics->forward(critic, inputs_.data(), C, ws_);
    float* sampled_dq = step.critics->output_grad(critic, ws_);
    std::fill(sampled_dq, sampled_dq + k_ * B, 0.0f);
    const double lse =
        losses::logsumexp_penalty(step.critics->output(critic, ws_), k_, B, weight_, sampled_dq);
    step.critics->backward(critic, inputs_.data(), C, /*weights=*/true, ws_);
    return lse - weight_ * losses::mean(q, B);
  }

 private:
  float weight_;
  int64_t k_;
  torch::Tensor sampled_;      // [K * B, A]
  std::vector<float> inputs_;  // [K * B, C]
  StackedMlps::Workspace ws_;
};

}  // namespace

std::unique_ptr<CriticTerm> make_cql_penalty(const AgentConfig& config) {
  return std::make_unique<CqlPenalty>(config.sac.cql_weight, config.sac.cql_actions);
}

}  // namespace sacher::agents
