// An agent whose networks see input features of the raw [observation, goal] rows
// (core/input_features.h). It wraps the plain agent made for features.output_dim inputs and
// transforms every input on the way in: acting, the normaliser, and both sides of each batch
// (the samplers have already written relabelled goals and n-step rows into the raw batch, so
// the features follow them). Torch-free: the inner agent owns every tensor.
#include <memory>

#include "sacher/agents/agent.h"
#include "sacher/core/check.h"

namespace sacher::agents {

namespace {

class FeaturedAgent final : public Agent {
 public:
  FeaturedAgent(std::unique_ptr<Agent> inner, const AgentDims& raw_dims,
                core::InputFeatures features)
      : inner_(std::move(inner)), raw_dims_(raw_dims), features_(std::move(features)) {}

  void act(const float* obs_goal, int n, bool deterministic, float* action) override {
    inner_->act(transform(obs_goal, n), n, deterministic, action);
  }
  PolicyStats policy_stats(const float* obs_goal, int n) override {
    return inner_->policy_stats(transform(obs_goal, n), n);
  }
  void start_episode() override { inner_->start_episode(); }
  void observe(const float* obs_goal, int n) override {
    inner_->observe(transform(obs_goal, n), n);
  }
  UpdateStats update(const core::Batch& batch) override {
    SACHER_CHECK(batch.obs_dim == raw_dims_.obs_dim && batch.goal_dim == raw_dims_.goal_dim &&
                     batch.action_dim == raw_dims_.action_dim,
                 "update: batch dims (obs "
                     << batch.obs_dim << ", goal " << batch.goal_dim << ", action "
                     << batch.action_dim << ") differ from the agent's raw inputs (obs "
                     << raw_dims_.obs_dim << ", goal " << raw_dims_.goal_dim << ", action "
                     << raw_dims_.action_dim << ")");
    const size_t rows = static_cast<size_t>(batch.size);
    SACHER_CHECK(batch.obs_goal.size() == rows * features_.input_dim() &&
                     batch.next_obs_goal.size() == rows * features_.input_dim(),
                 "update: the batch arrays are not sized for " << batch.size << " rows");
    featured_.resize(batch.size, features_.output_dim, 0, batch.action_dim);
    features_.compute(batch.obs_goal.data(), batch.size, featured_.obs_goal.data());
    features_.compute(batch.next_obs_goal.data(), batch.size, featured_.next_obs_goal.data());
    featured_.action = batch.action;
    featured_.reward = batch.reward;
    featured_.done = batch.done;
    featured_.discount = batch.discount;
    return inner_->update(featured_);
  }
  void set_learning_rate_scale(double scale) override { inner_->set_learning_rate_scale(scale); }
  void save(const std::string& path) const override { inner_->save(path); }
  void load(const std::string& path) override { inner_->load(path); }
  void export_policy(const std::string& path, const ExportInfo& info) const override {
    ExportInfo with_features = info;
    with_features.features = features_;
    inner_->export_policy(path, with_features);
  }
  int64_t update_count() const override { return inner_->update_count(); }
  std::string algorithm() const override { return inner_->algorithm(); }
  AgentDims dims() const override { return raw_dims_; }
  const AgentConfig& config() const override { return inner_->config(); }

 private:
  // The features of `n` raw rows, in scratch_ (valid until the next call).
  const float* transform(const float* raw, int n) {
    SACHER_CHECK(n >= 1, "act: expected n >= 1 rows, got " << n);
    scratch_.resize(static_cast<size_t>(n) * features_.output_dim);
    features_.compute(raw, n, scratch_.data());
    return scratch_.data();
  }

  std::unique_ptr<Agent> inner_;
  AgentDims raw_dims_;
  core::InputFeatures features_;
  std::vector<float> scratch_;  // featured rows of act() and observe()
  core::Batch featured_;        // the batch as the inner agent sees it
};

}  // namespace

std::unique_ptr<Agent> make_agent(const AgentConfig& config, const AgentDims& dims,
                                  uint64_t trial_seed, const core::InputFeatures& features) {
  SACHER_CHECK(features.name == config.input_features,
               "agent.input_features: the agent is configured for '"
                   << config.input_features << "' but was given the feature set '" << features.name
                   << "'");
  SACHER_CHECK(features.obs_dim == dims.obs_dim && features.goal_dim == dims.goal_dim,
               "agent.input_features: '" << features.name << "' reads rows of obs "
                                         << features.obs_dim << " + goal " << features.goal_dim
                                         << ", the agent's inputs are obs " << dims.obs_dim
                                         << " + goal " << dims.goal_dim);
  if (features.identity()) return make_agent(config, dims, trial_seed);
  SACHER_CHECK(features.output_dim >= 1 && features.compute && !features.torchscript.empty(),
               "agent.input_features: '" << features.name
                                         << "' needs an output size, a function and its "
                                            "TorchScript source");
  const AgentDims inner_dims{features.output_dim, 0, dims.action_dim};
  return std::make_unique<FeaturedAgent>(make_agent(config, inner_dims, trial_seed), dims,
                                         features);
}

}  // namespace sacher::agents
