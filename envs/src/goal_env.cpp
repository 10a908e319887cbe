#include "sacher/envs/goal_env.h"

#include <memory>

#include "sacher/core/check.h"

namespace sacher::envs {

const char* headline_name(Headline headline) {
  switch (headline) {
    case Headline::kCleanSuccess:
      return "clean_success";
    case Headline::kSuccess:
      return "success";
    case Headline::kReturn:
      return "return";
  }
  return "?";
}

core::InputFeatures GoalEnv::input_features(const std::string& name) const {
  const auto offered = input_feature_sets();
  std::string names;
  for (const auto& n : offered) names += (names.empty() ? "" : ", ") + n;
  SACHER_CHECK(name == "raw",
               "input features '" << name << "': env " << spec().id << " offers {" << names << "}");
  return core::raw_features(spec().obs_dim, spec().goal_dim);
}

ReferenceController random_controller(int action_dim) {
  return {"random", "uniform random actions in [-1, 1]",
          [action_dim](uint64_t seed) -> ControllerFn {
            auto rng = std::make_shared<core::Rng>(seed);
            return [rng, action_dim](const float*, float* action) {
              for (int i = 0; i < action_dim; ++i)
                action[i] = static_cast<float>(core::uniform(*rng, -1.0, 1.0));
            };
          }};
}

core::GoalFunctions goal_functions(const GoalEnv& env) {
  core::GoalFunctions f;
  f.reward = [&env](const float* o, const float* a, const float* g, int n, float* r) {
    env.compute_reward(o, a, g, n, r);
  };
  f.terminated = [&env](const float* o, const float* a, const float* g, int n, uint8_t* t) {
    env.compute_terminated(o, a, g, n, t);
  };
  return f;
}

}  // namespace sacher::envs
