#include "sacher/envs/goal_env.h"

#include "sacher/core/check.h"

namespace sacher::envs {

core::InputFeatures GoalEnv::input_features(const std::string& name) const {
  const auto offered = input_feature_sets();
  std::string names;
  for (const auto& n : offered) names += (names.empty() ? "" : ", ") + n;
  SACHER_CHECK(name == "raw",
               "input features '" << name << "': env " << spec().id << " offers {" << names << "}");
  return core::raw_features(spec().obs_dim, spec().goal_dim);
}

}  // namespace sacher::envs
