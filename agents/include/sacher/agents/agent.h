#pragma once
// The agent interface the trainer drives, its configuration and its factory (torch-free).
//
// Agents see network inputs [observation, desired_goal] (the goal merged into the state, paper
// Sec. 2.3) and act in [-1, 1]^action_dim; the environment scales and clips. The trainer owns
// the environment, the replay storage and the sampler, and hands the agent ready batches.
//
// Algorithms: "sac" (Haarnoja et al. 2018, paper Sec. 2.1, eqs. 2-6), "ddpg" (Lillicrap et al.
// 2016) and "td3" (Fujimoto et al. 2018). SACHER is "sac" fed by the HER sampler.
//
// Random streams (core/rng.h): network initialisation and policy noise (SAC sampling and its
// gSDE exploration matrices, TD3 target smoothing) draw from a torch CPU generator seeded with
// derive_seed(trial_seed, "torch"); DDPG/TD3 exploration noise (Gaussian or Ornstein-Uhlenbeck)
// draws from core::make_rng(trial_seed, "exploration"). The global torch generator is never used.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sacher/core/config.h"
#include "sacher/core/input_features.h"
#include "sacher/core/replay.h"

namespace sacher::agents {

/// Input and output sizes of an agent: networks see obs_dim + goal_dim inputs.
struct AgentDims {
  int obs_dim = 0;
  int goal_dim = 0;
  int action_dim = 0;
};

/// What one update measured (losses before the optimiser steps of that update).
struct UpdateStats {
  double critic_loss = 0.0;  ///< mean squared Bellman error (SAC: 1/2 sum over both critics)
  /// The algorithm's own actor loss of the latest actor step (delayed actors keep the last
  /// value); the actor's loss terms are reported apart, below.
  double actor_loss = 0.0;
  double alpha = 0.0;       ///< SAC temperature used in this update; 0 for DDPG/TD3
  double alpha_loss = 0.0;  ///< SAC temperature loss, eq. (6); 0 when not learned or DDPG/TD3
  double entropy = 0.0;     ///< SAC estimate -E[log pi(a|s)] on the batch; 0 for DDPG/TD3
  double q_mean = 0.0;      ///< mean of the (first) critic on the batch's (s, a)
  /// The loss terms' values (agents/src/loss_terms.h), 0 when a term is off: CQL's penalty,
  /// summed over the critics, and the action penalty of the latest actor step.
  double cql_penalty = 0.0;
  double action_penalty = 0.0;

  /// Each statistic by name; checkpoints store them by these names, so adding one is a line
  /// here (a checkpoint without it reads 0). The first six are in the order the positional
  /// checkpoints written before named statistics stored them.
  struct Field {
    const char* name;
    double UpdateStats::*value;
  };
  static const std::vector<Field>& fields() {
    static const std::vector<Field> list = {{"critic_loss", &UpdateStats::critic_loss},
                                            {"actor_loss", &UpdateStats::actor_loss},
                                            {"alpha", &UpdateStats::alpha},
                                            {"alpha_loss", &UpdateStats::alpha_loss},
                                            {"entropy", &UpdateStats::entropy},
                                            {"q_mean", &UpdateStats::q_mean},
                                            {"cql_penalty", &UpdateStats::cql_penalty},
                                            {"action_penalty", &UpdateStats::action_penalty}};
    return list;
  }
};

/// The policy's action distribution on a set of inputs (SAC: the Gaussian before tanh), for
/// diagnostics; NaN where the algorithm has no such distribution (DDPG, TD3).
struct PolicyStats {
  double mean_abs_mu =
      std::numeric_limits<double>::quiet_NaN();  ///< mean |mu| over rows and actions
  /// mean exp(clamped log_std); gSDE: mean sqrt(sum_i h_i^2 exp(log_std_ij)^2 + 1e-6)
  double mean_sigma = std::numeric_limits<double>::quiet_NaN();
};

/// What the exported policy needs from the environment.
struct ExportInfo {
  std::string env_id;               ///< e.g. "uav-landing-v0"
  std::vector<float> action_scale;  ///< [action_dim]; env action = clip(a, -1, 1) * scale
  /// Input features computed inside the policy before the networks (default: raw input).
  core::InputFeatures features;
};

/// The nonlinearity between hidden layers (`agent.activation`: relu | tanh).
enum class Activation { kRelu, kTanh };
/// "relu" or "tanh"; throws Error naming the value otherwise.
Activation parse_activation(const std::string& name);
/// The key's text and TorchScript builtin name of `activation` ("relu", "tanh").
std::string activation_name(Activation activation);

/// Where the networks live (`agent.device`): the CPU only, because the updates are explicit
/// products on flat buffers (flat_update.h); the autograd versions they are tested against are
/// in tests/agents.
enum class Device { kCpu };
/// "cpu"; throws Error naming the value and the accepted ones otherwise.
Device parse_device(const std::string& name);
/// The key's text of `device` ("cpu").
std::string device_name(Device device);

/// SAC's own keys (of the `agent` mapping, flat in YAML like every other key).
struct SacConfig {
  /// 2: twin critics, the minimum of the two in the target and the actor loss (paper eqs. 4-5,
  /// Fujimoto et al.'s clipped double Q); 1: a single critic, as DDPG has.
  int critics = 2;
  double lr_alpha = 3e-4;        ///< Adam learning rate of log alpha (lambda)
  double target_entropy = -1.0;  ///< target entropy H_bar (Table 1: -1 = -action_dim)
  double initial_alpha = 1.0;    ///< temperature at the start (SB3 "auto": 1.0)
  bool learn_alpha = true;       ///< learn log alpha with eq. (6); else alpha fixed
  double log_std_min = -20.0;    ///< log-std clamp, lower bound (SB3)
  double log_std_max = 2.0;      ///< log-std clamp, upper bound (SB3)
  /// Critic-side term, CQL's penalty with uniform actions (Kumar et al. 2020): each critic's
  /// loss adds cql_weight * mean_i [logsumexp_k Q(s_i, u_ik) - Q(s_i, a_i)], u_ik ~ U(-1, 1)^A,
  /// k < cql_actions (0: none; docs/extending.md).
  double cql_weight = 0.0;
  int cql_actions = 10;
  /// Generalised state-dependent exploration (gSDE; Raffin et al. 2022, SB3 SAC use_sde): the
  /// policy is tanh(mu(s) + h(s) E) with mu = hardtanh(mean head, -2, 2), h the actor's last
  /// hidden layer and E [H, A] an exploration matrix of N(0, exp(log_std)^2) entries, log_std a
  /// learned [H, A] matrix in place of the log-std head (log_std_min and log_std_max unused).
  /// An update samples E once for all its draws; acting keeps one E per episode (start_episode)
  /// or per sde_sample_freq noisy acts.
  bool use_sde = false;
  double log_std_init = -3.0;  ///< gSDE: every log_std entry at the start (SB3; the zoo -3.67)
  int sde_sample_freq = -1;    ///< gSDE: a new acting E every n noisy acts; -1: once an episode
};

/// TD3's own keys (its actor delay is actor_update_interval, which every algorithm has).
struct Td3Config {
  double policy_noise = 0.2;  ///< target policy smoothing noise std
  double noise_clip = 0.5;    ///< smoothing noise clip
};

/// What sets TD3 apart from DDPG (Stable-Baselines3 makes DDPG a TD3 configuration the same way);
/// the delays are keys of both (actor_update_interval, target_update_interval).
struct DeterministicRule {
  int critics = 2;               ///< 2: clipped double Q in the target (TD3); 1 (DDPG)
  bool target_smoothing = true;  ///< TD3's clipped noise on the target action
  static DeterministicRule td3() { return {2, true}; }
  static DeterministicRule ddpg() { return {1, false}; }
};

/// Every agent hyperparameter; each one is a key of the `agent` mapping (defaults: Table 1):
/// the fields every algorithm reads, then those two of them share, then each one's own.
struct AgentConfig {
  std::string algorithm = "sac";  ///< a name of algorithm_registry(): sac | ddpg | td3
  /// Feature set the networks see, one the environment offers (core/input_features.h);
  /// "raw" = [observation, desired_goal] as the environment gives them (the paper).
  std::string input_features = "raw";
  std::vector<int> hidden = {256, 256};       ///< hidden layer widths of actor and critics
  Activation activation = Activation::kRelu;  ///< between hidden layers (parsed when loaded)
  double lr_actor = 3e-4;                     ///< Adam learning rate of the actor (lambda_pi)
  double lr_critic = 3e-4;                    ///< Adam learning rate of the critics (lambda_Q)
  double gamma = 0.99;                        ///< discount factor
  double tau = 0.005;                   ///< Polyak target smoothing coefficient (delta), in (0, 1]
  int batch_size = 256;                 ///< minibatch size the trainer samples
  bool normalize_observations = false;  ///< running mean/std normaliser on network inputs
  double normalizer_clip = 5.0;         ///< normalised inputs clipped to [-clip, clip] (OpenAI HER)
  double normalizer_eps = 0.01;         ///< std floor: std = sqrt(max(eps^2, var)) (OpenAI HER)
  Device device = Device::kCpu;         ///< where the networks live (parsed when loaded)

  /// The actor (SAC: and alpha) steps every n updates: TD3's policy delay (TD3 default 2).
  int actor_update_interval = 1;
  int target_update_interval = 1;  ///< the Polyak step every n updates (TD3 default 2)
  /// DDPG, TD3: the action noise std (action units): of each draw (normal), or the sigma of the
  /// Ornstein-Uhlenbeck process (rl-baselines3-zoo's noise_std).
  double exploration_noise = 0.1;
  /// DDPG, TD3: "normal" (independent Gaussian draws) or "ornstein_uhlenbeck" (SB3's
  /// OrnsteinUhlenbeckActionNoise with mean 0: x <- x + ou_theta (0 - x) ou_dt +
  /// exploration_noise sqrt(ou_dt) N(0, 1), from x = 0 at the start of every episode).
  std::string noise_type = "normal";
  double ou_theta = 0.15;  ///< DDPG, TD3: the Ornstein-Uhlenbeck pull towards 0 (SB3 theta)
  double ou_dt = 0.01;     ///< DDPG, TD3: the Ornstein-Uhlenbeck time step (SB3 dt)
  /// Actor-side term: the actor loss adds action_penalty * mean_i |a_i|^2 of the policy's
  /// actions a in [-1, 1]^A (0: none; docs/extending.md).
  double action_penalty = 0.0;
  /// The TD target clipped to [target_min, target_max], as the HER paper clips it to
  /// [-1 / (1 - gamma), 0] for its -1 / 0 rewards; both 0 (the default): no clip.
  double target_min = 0.0;
  double target_max = 0.0;
  bool clips_target() const { return target_min != 0.0 || target_max != 0.0; }

  SacConfig sac;  ///< SAC only
  Td3Config td3;  ///< TD3 only
};

/// The defaults of `algorithm`: Table 1, and for TD3 the actor and targets every 2 updates
/// (Fujimoto et al. 2018). Start a config built in code from these.
AgentConfig default_agent_config(const std::string& algorithm);

/// Reads the `agent` mapping `node` (e.g. root.child("agent")): `algorithm`, then the keys
/// that algorithm has (agent_keys); a key of another algorithm is an error naming the keys it
/// does have, except with its default value (run folders from before the key sets list every
/// key), which is dropped. Reads every AgentConfig field of the algorithm,
/// default_agent_config for absent keys (TD3's old `policy_delay: n` reads as both intervals n);
/// throws Error naming the YAML path for a bad value. The caller calls finish() on the root.
AgentConfig load_agent_config(core::Config& node);

/// The keys of the `agent` mapping that `algorithm` has (every algorithm's, then its own), in
/// the order the resolved config lists them. A key of another algorithm is an error.
std::vector<std::string> agent_keys(const std::string& algorithm);
/// The algorithms that have `key` (empty for an unknown key).
std::vector<std::string> algorithms_with_key(const std::string& key);
/// Throws Error naming the field when a value is out of its range (for configs built in code).
void check_agent_config(const AgentConfig& config);

/// An off-policy actor-critic learner with its whole training state.
class Agent {
 public:
  virtual ~Agent() = default;

  /// Actions for `n` raw inputs. obs_goal: [n, obs_dim + goal_dim] float32 row-major;
  /// action: [n, action_dim] in [-1, 1], written by the call. `deterministic`: the mean
  /// (SAC) or noise-free (DDPG/TD3) action; otherwise exploration noise is added.
  virtual void act(const float* obs_goal, int n, bool deterministic, float* action) = 0;
  /// The action distribution on `n` raw inputs (no random draws: training is unchanged).
  virtual PolicyStats policy_stats(const float* /*obs_goal*/, int /*n*/) { return {}; }
  /// A training episode begins (the trainer calls it right after the environment's reset):
  /// exploration that lasts an episode starts afresh (DDPG/TD3's Ornstein-Uhlenbeck noise returns
  /// to 0; SAC with gSDE samples a new exploration matrix). Not needed for deterministic acts.
  virtual void start_episode() {}
  /// Feeds raw inputs obs_goal: [n, obs_dim + goal_dim] to the running normaliser (a no-op
  /// when normalize_observations is off).
  virtual void observe(const float* obs_goal, int n) = 0;
  /// One gradient update on `batch` (dims must match the agent).
  virtual UpdateStats update(const core::Batch& batch) = 0;
  /// The updates from now on step with every configured learning rate (lr_actor, lr_critic,
  /// SAC's lr_alpha) times `scale` >= 0 (1 at construction); throws Error for a negative or
  /// non-finite scale. Not part of the checkpoint: the trainer sets it before every epoch from
  /// train.lr_decay_start and train.lr_final_scale.
  virtual void set_learning_rate_scale(double scale) = 0;

  /// Writes the whole training state to `path` atomically; throws Error naming the path.
  virtual void save(const std::string& path) const = 0;
  /// Restores a state written by save() of the same algorithm, dims and network sizes;
  /// throws Error naming the path otherwise.
  virtual void load(const std::string& path) = 0;
  /// Writes the deterministic policy as TorchScript to `path` (atomically): forward takes raw
  /// inputs [B, obs_dim + goal_dim] float32 and returns env actions [B, action_dim].
  virtual void export_policy(const std::string& path, const ExportInfo& info) const = 0;

  /// Number of update() calls so far (restored by load()).
  virtual int64_t update_count() const = 0;
  /// "sac", "ddpg" or "td3".
  virtual std::string algorithm() const = 0;
  /// The sizes the agent was made with.
  virtual AgentDims dims() const = 0;
  /// The configuration the agent was made with.
  virtual const AgentConfig& config() const = 0;
};

/// One algorithm make_agent can build.
struct AlgorithmEntry {
  std::string name;         ///< the value of agent.algorithm
  std::string description;  ///< one line: what it is, where it comes from
  std::function<std::unique_ptr<Agent>(const AgentConfig&, const AgentDims&, uint64_t trial_seed)>
      make;
};

/// The registration table: every algorithm declared once, in one place (agents/src/registry.cpp).
/// The config loader's list of names and make_agent both read it.
const std::vector<AlgorithmEntry>& algorithm_registry();
/// The names in the registration table, in its order.
std::vector<std::string> algorithm_names();

/// Makes the agent named by config.algorithm; throws Error for a bad config or dims.
std::unique_ptr<Agent> make_agent(const AgentConfig& config, const AgentDims& dims,
                                  uint64_t trial_seed);

/// The same agent seeing `features` of its raw inputs: it still takes raw inputs and raw
/// batches (HER-relabelled goals included) and computes the features before every network
/// call; its networks are made for features.output_dim inputs, and its exported policy
/// computes the features inside. `features.name` must equal config.input_features and its
/// sizes `dims`. Raw features give the plain agent.
std::unique_ptr<Agent> make_agent(const AgentConfig& config, const AgentDims& dims,
                                  uint64_t trial_seed, const core::InputFeatures& features);

}  // namespace sacher::agents
