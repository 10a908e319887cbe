// The action penalty (agent.action_penalty, every algorithm): the actor's loss adds
// w * mean_i |a_i|^2 of the policy's actions, which keeps them off the tanh's saturated ends.
#include "loss_terms.h"
#include "losses.h"

namespace sacher::agents {

namespace {

class ActionPenalty final : public ActorTerm {
 public:
  explicit ActionPenalty(double weight) : weight_(static_cast<float>(weight)) {}
  double UpdateStats::*stat() const override { return &UpdateStats::action_penalty; }
  double add(const ActorStep& step, float* d_action) override {
    return losses::action_penalty(step.actions, step.stride, step.rows, step.dim, weight_,
                                  d_action);
  }

 private:
  float weight_;
};

}  // namespace

std::unique_ptr<ActorTerm> make_action_penalty(const AgentConfig& config) {
  return std::make_unique<ActionPenalty>(config.action_penalty);
}

}  // namespace sacher::agents
