#pragma once
// One epoch's metrics as one record: named values in order, each in a group, that feed
// progress.csv (the column), TensorBoard (the tag <group>/<name>), the trial's log line and its
// status. Logging a new quantity is one add() where it is computed:
//   record.add("policy", "sigma", mean_sigma);   // column policy_sigma, tag policy/sigma
// Columns are <group>_<name>, except in the groups whose columns are the plain names (time:
// epoch, env_steps, updates, wall_time_s; losses: critic_loss, actor_loss, alpha, entropy).
// A column added by a newer build goes at the end: an older progress.csv resumes with it.
#include <string>
#include <utility>
#include <vector>

namespace sacher::experiments {

class EpochRecord {
 public:
  /// Appends a value; throws Error when its column is already in the record.
  void add(const std::string& group, const std::string& name, double value);
  /// The progress.csv columns, in order.
  std::vector<std::string> columns() const;
  /// The values, in the columns' order.
  std::vector<double> values() const;
  /// The TensorBoard tags with their values.
  std::vector<std::pair<std::string, double>> tags() const;
  /// The value of `column`; throws Error naming it when absent.
  double get(const std::string& column) const;
  /// "eval_success 0.81, eval_collision 0.14, ..." of the groups given (all when empty).
  std::string line(const std::vector<std::string>& groups = {}) const;

 private:
  struct Entry {
    std::string group, name, column;
    double value;
  };
  std::vector<Entry> entries_;
};

}  // namespace sacher::experiments
