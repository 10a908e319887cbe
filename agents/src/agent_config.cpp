// Agent hyperparameters from the `agent` YAML mapping (torch-free). Defaults: paper Table 1;
// where the paper is silent, Stable-Baselines3 (SAC log-std bounds, initial alpha, gSDE,
// Ornstein-Uhlenbeck noise) and the TD3 paper (policy noise 0.2, clip 0.5, delay 2).
//
// Every key is declared once below, with its rule: the YAML loader reads it through the rule
// and check_agent_config (configs built in code) checks the same rule, in the same words.
#include <algorithm>
#include <functional>
#include <sstream>

#include "sacher/agents/agent.h"
#include "sacher/core/check.h"

namespace sacher::agents {

Activation parse_activation(const std::string& name) {
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  SACHER_CHECK(false, "unknown activation '" << name << "' (expected relu or tanh)");
}

std::string activation_name(Activation activation) {
  return activation == Activation::kRelu ? "relu" : "tanh";
}

Device parse_device(const std::string& name) {
  if (name == "cpu") return Device::kCpu;
  SACHER_CHECK(false, "unknown device '"
                          << name
                          << "' (expected cpu: the updates are explicit products on the CPU)");
}

std::string device_name(Device) { return "cpu"; }

namespace {

template <class T>
std::string shown(const T& value) {
  std::ostringstream s;
  if constexpr (std::is_same_v<T, std::string>)
    s << "'" << value << "'";
  else if constexpr (std::is_same_v<T, bool>)
    s << (value ? "true" : "false");
  else if constexpr (std::is_arithmetic_v<T>)
    s << core::rule_number(static_cast<double>(value));
  else
    s << value;
  return s.str();
}

// One key of the `agent` mapping: how it is read, how a value built in code is checked, and
// which algorithms have it (empty: every algorithm).
struct Field {
  std::string key;  // "" for a rule over several keys
  std::function<void(core::Config&, AgentConfig&)> load;
  std::function<void(const AgentConfig&)> check;
  std::function<bool(const AgentConfig&, const AgentConfig&)> same;  // the field's values agree
  std::vector<std::string> algorithms;

  bool applies_to(const std::string& algorithm) const {
    return algorithms.empty() ||
           std::find(algorithms.begin(), algorithms.end(), algorithm) != algorithms.end();
  }
  Field only(std::vector<std::string> names) const {
    Field f = *this;
    f.algorithms = std::move(names);
    return f;
  }
};

template <class T>
std::function<bool(const AgentConfig&, const AgentConfig&)> same_member(T AgentConfig::*member) {
  return [=](const AgentConfig& a, const AgentConfig& b) { return a.*member == b.*member; };
}
template <class Group, class T>
std::function<bool(const AgentConfig&, const AgentConfig&)> same_member(Group AgentConfig::*group,
                                                                        T Group::*member) {
  return [=](const AgentConfig& a, const AgentConfig& b) {
    return (a.*group).*member == (b.*group).*member;
  };
}

template <class T>
Field field(const std::string& key, T AgentConfig::*member, core::Rule<T> rule) {
  return {
      key,
      [=](core::Config& node, AgentConfig& c) { c.*member = node.get<T>(key, c.*member, rule); },
      [=](const AgentConfig& c) {
        SACHER_CHECK(rule.ok(c.*member), "agent." << key << ": expected " << rule.expected
                                                  << ", got " << shown(c.*member));
      },
      same_member(member),
      {}};
}

// A key of one algorithm's own struct (AgentConfig::sac, ::td3).
template <class Group, class T>
Field field(const std::string& key, Group AgentConfig::*group, T Group::*member,
            core::Rule<T> rule) {
  return {key,
          [=](core::Config& node, AgentConfig& c) {
            (c.*group).*member = node.get<T>(key, (c.*group).*member, rule);
          },
          [=](const AgentConfig& c) {
            SACHER_CHECK(rule.ok((c.*group).*member), "agent." << key << ": expected "
                                                               << rule.expected << ", got "
                                                               << shown((c.*group).*member));
          },
          same_member(group, member),
          {}};
}

template <class Group, class T>
Field field(const std::string& key, Group AgentConfig::*group, T Group::*member) {  // any value
  return {key,
          [=](core::Config& node, AgentConfig& c) {
            (c.*group).*member = node.get<T>(key, (c.*group).*member);
          },
          [](const AgentConfig&) {},
          same_member(group, member),
          {}};
}

template <class T>
Field field(const std::string& key, T AgentConfig::*member) {  // any value of its type
  return {key,
          [=](core::Config& node, AgentConfig& c) { c.*member = node.get<T>(key, c.*member); },
          [](const AgentConfig&) {},
          same_member(member),
          {}};
}

// The widths: at least one, each >= 1.
Field hidden_field() {
  const core::Rule<int> width = core::at_least(1);
  return {
      "hidden",
      [=](core::Config& node, AgentConfig& c) {
        c.hidden = node.get<std::vector<int>>("hidden", c.hidden, width);
        if (c.hidden.empty())
          node.fail("hidden", "expected at least one hidden layer width, got []");
      },
      [=](const AgentConfig& c) {
        SACHER_CHECK(!c.hidden.empty(), "agent.hidden: expected at least one hidden layer width");
        for (int w : c.hidden)
          SACHER_CHECK(width.ok(w), "agent.hidden: expected " << width.expected << ", got " << w);
      },
      same_member(&AgentConfig::hidden),
      {}};
}

// The activation: its text in YAML, the enum in AgentConfig.
Field activation_field() {
  const core::Rule<std::string> names = core::one_of({"relu", "tanh"});
  return {"activation",
          [=](core::Config& node, AgentConfig& c) {
            c.activation = parse_activation(
                node.get<std::string>("activation", activation_name(c.activation), names));
          },
          [](const AgentConfig&) {},  // every enum value is valid
          same_member(&AgentConfig::activation),
          {}};
}

// The device: its text in YAML, the enum in AgentConfig.
Field device_field() {
  const core::Rule<std::string> names = core::one_of({"cpu"});
  return {"device",
          [=](core::Config& node, AgentConfig& c) {
            c.device = parse_device(node.get<std::string>("device", device_name(c.device), names));
          },
          [](const AgentConfig&) {},  // every enum value is valid
          same_member(&AgentConfig::device),
          {}};
}

// log_std_max > log_std_min (read after both).
Field target_order_field() {
  return {"",
          [](core::Config& node, AgentConfig& c) {
            if (c.clips_target() && !(c.target_min < c.target_max))
              node.fail("target_max", "expected a value > target_min (" +
                                          core::rule_number(c.target_min) + "), got " +
                                          core::rule_number(c.target_max));
          },
          [](const AgentConfig& c) {
            SACHER_CHECK(!c.clips_target() || c.target_min < c.target_max,
                         "agent.target_max: expected a value > target_min ("
                             << core::rule_number(c.target_min) << "), got "
                             << core::rule_number(c.target_max));
          },
          [](const AgentConfig&, const AgentConfig&) { return true; },
          {}};
}

Field log_std_order_field() {
  return {"",
          [](core::Config& node, AgentConfig& c) {
            if (!(c.sac.log_std_min < c.sac.log_std_max))
              node.fail("log_std_max", "expected a value > log_std_min (" +
                                           core::rule_number(c.sac.log_std_min) + "), got " +
                                           core::rule_number(c.sac.log_std_max));
          },
          [](const AgentConfig& c) {
            SACHER_CHECK(c.sac.log_std_min < c.sac.log_std_max,
                         "agent.log_std_max: expected a value > log_std_min ("
                             << core::rule_number(c.sac.log_std_min) << "), got "
                             << core::rule_number(c.sac.log_std_max));
          },
          [](const AgentConfig&, const AgentConfig&) { return true; },
          {}};
}

// Every key, in the order the resolved config.yaml lists them, each with the algorithms that
// have it: the keys every algorithm reads, then SAC's, DDPG's and TD3's.
const std::vector<Field>& fields() {
  using core::at_least;
  using core::greater_than;
  using core::in_open_closed;
  using core::in_range;
  using C = AgentConfig;
  const std::vector<std::string> sac = {"sac"}, ddpg_td3 = {"ddpg", "td3"}, td3 = {"td3"};
  static const std::vector<Field> table = {
      field("algorithm", &C::algorithm, core::one_of(algorithm_names())),
      field("input_features", &C::input_features,
            core::Rule<std::string>{[](const std::string& v) { return !v.empty(); },
                                    "a feature set name"}),
      hidden_field(),
      activation_field(),
      field("lr_actor", &C::lr_actor, greater_than(0.0)),
      field("lr_critic", &C::lr_critic, greater_than(0.0)),
      field("lr_alpha", &C::sac, &SacConfig::lr_alpha, greater_than(0.0)).only(sac),
      field("critics", &C::sac, &SacConfig::critics, in_range(1, 2)).only(sac),
      field("gamma", &C::gamma, in_range(0.0, 1.0)),
      field("tau", &C::tau, in_open_closed(0.0, 1.0)),
      field("batch_size", &C::batch_size, at_least(1)),
      field("target_entropy", &C::sac, &SacConfig::target_entropy).only(sac),
      field("initial_alpha", &C::sac, &SacConfig::initial_alpha, greater_than(0.0)).only(sac),
      field("learn_alpha", &C::sac, &SacConfig::learn_alpha).only(sac),
      field("log_std_min", &C::sac, &SacConfig::log_std_min).only(sac),
      field("log_std_max", &C::sac, &SacConfig::log_std_max).only(sac),
      log_std_order_field().only(sac),
      field("cql_weight", &C::sac, &SacConfig::cql_weight, at_least(0.0)).only(sac),
      field("cql_actions", &C::sac, &SacConfig::cql_actions, at_least(1)).only(sac),
      field("use_sde", &C::sac, &SacConfig::use_sde).only(sac),
      field("log_std_init", &C::sac, &SacConfig::log_std_init).only(sac),
      field("sde_sample_freq", &C::sac, &SacConfig::sde_sample_freq,
            core::Rule<int>{[](const int& v) { return v == -1 || v >= 1; },
                            "-1 (once an episode) or a value >= 1"})
          .only(sac),
      field("actor_update_interval", &C::actor_update_interval, at_least(1)),
      field("target_update_interval", &C::target_update_interval, at_least(1)),
      field("exploration_noise", &C::exploration_noise, at_least(0.0)).only(ddpg_td3),
      field("noise_type", &C::noise_type, core::one_of({"normal", "ornstein_uhlenbeck"}))
          .only(ddpg_td3),
      field("ou_theta", &C::ou_theta, at_least(0.0)).only(ddpg_td3),
      field("ou_dt", &C::ou_dt, greater_than(0.0)).only(ddpg_td3),
      field("policy_noise", &C::td3, &Td3Config::policy_noise, at_least(0.0)).only(td3),
      field("noise_clip", &C::td3, &Td3Config::noise_clip, at_least(0.0)).only(td3),
      field("action_penalty", &C::action_penalty, at_least(0.0)),
      field("target_min", &C::target_min),
      field("target_max", &C::target_max),
      target_order_field(),
      field("normalize_observations", &C::normalize_observations),
      field("normalizer_clip", &C::normalizer_clip, greater_than(0.0)),
      field("normalizer_eps", &C::normalizer_eps, greater_than(0.0)),
      device_field(),
  };
  return table;
}

}  // namespace

std::vector<std::string> agent_keys(const std::string& algorithm) {
  std::vector<std::string> keys;
  for (const Field& f : fields())
    if (!f.key.empty() && f.applies_to(algorithm)) keys.push_back(f.key);
  return keys;
}

std::vector<std::string> algorithms_with_key(const std::string& key) {
  std::vector<std::string> names;
  for (const Field& f : fields())
    if (f.key == key)
      for (const auto& a : algorithm_names())
        if (f.applies_to(a)) names.push_back(a);
  return names;
}

AgentConfig default_agent_config(const std::string& algorithm) {
  AgentConfig c;
  c.algorithm = algorithm;
  if (algorithm == "td3") c.actor_update_interval = c.target_update_interval = 2;
  return c;
}

namespace {

// TD3's delay had its own key, `policy_delay` (actor and targets every n updates), before it
// became actor_update_interval and target_update_interval: it reads as both. On the other
// algorithms, run folders from before the key sets list it with its default (2), dropped.
void read_old_policy_delay(core::Config& node, AgentConfig& c) {
  if (!node.has("policy_delay")) return;
  if (c.algorithm != "td3") {
    YAML::Node value = node.take("policy_delay");
    if (!value.IsScalar() || value.Scalar() != "2")
      node.fail("policy_delay", "algorithm " + c.algorithm +
                                    " has no key policy_delay (TD3's old name of "
                                    "actor_update_interval); use actor_update_interval");
    return;
  }
  for (const char* key : {"actor_update_interval", "target_update_interval"})
    if (node.has(key))
      node.fail("policy_delay", std::string("the old name of actor_update_interval and "
                                            "target_update_interval: give those, not both (") +
                                    key + " is given)");
  const YAML::Node value = node.take("policy_delay");  // not listed in the resolved config
  int delay = 0;
  try {
    delay = value.as<int>();
  } catch (const YAML::Exception&) {
  }
  if (delay < 1)
    node.fail("policy_delay", "expected an integer >= 1, got '" +
                                  (value.IsScalar() ? value.Scalar() : core::to_yaml_text(value)) +
                                  "'");
  c.actor_update_interval = c.target_update_interval = delay;
}

}  // namespace

AgentConfig load_agent_config(core::Config& node) {
  // Run folders written while there were two update paths list this key: "fast" is the update
  // that is now the only one (such folders still report, and resume), anything else is gone.
  if (node.has("implementation")) {
    const YAML::Node value = node.take("implementation");
    if (!value.IsScalar() || value.Scalar() != "fast")
      node.fail("implementation",
                "retired: each algorithm has one update now (the autograd versions are test "
                "oracles); remove the key");
  }
  AgentConfig c;
  const auto& table = fields();
  table.front().load(node, c);  // the algorithm decides which keys and defaults follow
  c = default_agent_config(c.algorithm);
  read_old_policy_delay(node, c);
  for (size_t i = 1; i < table.size(); ++i) {
    const Field& f = table[i];
    if (f.applies_to(c.algorithm)) {
      f.load(node, c);
      continue;
    }
    if (f.key.empty() || !node.has(f.key)) continue;
    // A key of another algorithm. Run folders written before the key sets list every key with
    // its default: such a value is dropped; any other is an error.
    YAML::Node one(YAML::NodeType::Map);
    one[f.key] = node.take(f.key);
    auto scratch = core::Config::from_string(core::to_yaml_text(one), node.where(f.key));
    AgentConfig given = c;
    f.load(scratch, given);
    if (!f.same(given, c)) {
      std::string own, with;
      for (const auto& k : agent_keys(c.algorithm)) own += (own.empty() ? "" : ", ") + k;
      for (const auto& a : algorithms_with_key(f.key)) with += (with.empty() ? "" : ", ") + a;
      node.fail(f.key, "algorithm " + c.algorithm + " has no key " + f.key + " (it is " + with +
                           "'s); the keys of " + c.algorithm + " are: " + own);
    }
  }
  return c;
}

void check_agent_config(const AgentConfig& c) {
  for (const Field& f : fields()) f.check(c);
}

}  // namespace sacher::agents
