#pragma once
// Loss terms (learner layer): what a critic or actor step adds beside its algorithm's own loss.
// A term is a small type that owns its workspace (prepare), adds its gradient (add, the
// operations' convention of losses.h: into gradients the step zeroed) and reports its value as
// an UpdateStats field (stat). The steps of sac_update.cpp and deterministic_update.cpp loop
// over their terms; a new term is a file of its own (cql_penalty.cpp, action_penalty.cpp), its
// key, its line in critic_terms() or actor_terms() (loss_terms.cpp), its UpdateStats field and
// its row in the autograd oracle (tests/agents/autograd_learners.cpp).
#include <cstdint>
#include <memory>
#include <vector>

#include "sacher/agents/agent.h"

namespace at {
class Generator;
}  // namespace at

namespace sacher::agents {

class StackedMlps;  // flat_update.h

/// A critic step as its terms see it: the batch's critic inputs [rows, D + A] (normalised
/// observation and goal, then the stored action) and the critics they are fed to.
struct CriticStep {
  const float* inputs = nullptr;
  int64_t rows = 0, state_dim = 0, action_dim = 0;  // D and A; the row stride is D + A
  const StackedMlps* critics = nullptr;
  at::Generator* generator = nullptr;
};

/// A term of the critics' loss.
class CriticTerm {
 public:
  virtual ~CriticTerm() = default;
  /// The UpdateStats field its value goes to.
  virtual double UpdateStats::*stat() const = 0;
  /// Sizes the workspace for steps of `step`'s rows and sizes (called when the batch size
  /// changes; step.inputs and step.generator are not read).
  virtual void prepare(const CriticStep& step) = 0;
  /// Critic `critic`'s part, called after that critic's forward on the batch and before its
  /// backward: adds the gradient at the batch rows into dq [rows] (q: the critic's values
  /// there), may add into the critics' weight gradients through rows of its own, and returns
  /// its value (a mean over the batch). The critics are called in order, 0 first.
  virtual double add(const CriticStep& step, int critic, const float* q, float* dq) = 0;
};

/// An actor step's policy actions, as its terms see them: [rows, dim] with row stride `stride`.
struct ActorStep {
  const float* actions = nullptr;
  int64_t rows = 0, dim = 0, stride = 0;
};

/// A term of the actor's loss, a function of the policy's actions.
class ActorTerm {
 public:
  virtual ~ActorTerm() = default;
  /// The UpdateStats field its value goes to.
  virtual double UpdateStats::*stat() const = 0;
  /// Adds its gradient in the actions into d_action [rows, dim] and returns its value (a mean
  /// over the rows).
  virtual double add(const ActorStep& step, float* d_action) = 0;
};

/// The critic terms `config` asks for, in the order they add (none when every weight is 0).
std::vector<std::unique_ptr<CriticTerm>> critic_terms(const AgentConfig& config);
/// The actor terms `config` asks for.
std::vector<std::unique_ptr<ActorTerm>> actor_terms(const AgentConfig& config);

/// CQL's penalty (agent.cql_weight, agent.cql_actions; SAC), cql_penalty.cpp.
std::unique_ptr<CriticTerm> make_cql_penalty(const AgentConfig& config);
/// The action penalty (agent.action_penalty; every algorithm), action_penalty.cpp.
std::unique_ptr<ActorTerm> make_action_penalty(const AgentConfig& config);

}  // namespace sacher::agents
