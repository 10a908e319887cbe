#pragma once
// Strict YAML configuration: every key is read with a type, a default and a rule; keys that
// nobody reads are errors (a typo must never silently enter a result). Every value read,
// defaults included, is recorded into a "resolved" tree that is saved with each run.
//
// Error messages name the file, the line (where yaml-cpp knows it) and the key path:
//   experiments/quick.yaml:12: env.goal_radius: expected a number > 0, got -1
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace sacher::core {

/// A check on a value read from the config, with the words used when it fails.
template <class T>
struct Rule {
  std::function<bool(const T&)> ok;
  std::string expected;  ///< e.g. "a number in [0, 1]"
};

/// A number as rule messages print it: shortest form that reads back ("0.1", "1e-06").
std::string rule_number(double value);

template <class T>
Rule<T> in_range(T lo, T hi) {  ///< lo <= v <= hi
  return {[lo, hi](const T& v) { return lo <= v && v <= hi; },
          "a value in [" + rule_number(lo) + ", " + rule_number(hi) + "]"};
}
template <class T>
Rule<T> greater_than(T lo) {  ///< v > lo
  return {[lo](const T& v) { return v > lo; }, "a value > " + rule_number(lo)};
}
template <class T>
Rule<T> at_least(T lo) {  ///< v >= lo
  return {[lo](const T& v) { return v >= lo; }, "a value >= " + rule_number(lo)};
}
/// v in (lo, hi]
template <class T>
Rule<T> in_open_closed(T lo, T hi) {
  return {[lo, hi](const T& v) { return lo < v && v <= hi; },
          "a value in (" + rule_number(lo) + ", " + rule_number(hi) + "]"};
}
/// The string is one of `choices`.
Rule<std::string> one_of(std::vector<std::string> choices);

/// One mapping of a config file, with its key path. Copies share the file's bookkeeping.
class Config {
 public:
  /// Reads `path`, then applies `overrides` ("a.b.c=value", value parsed as YAML).
  /// Throws Error naming the file for a missing file, malformed YAML or a bad override.
  static Config load_file(const std::string& path, const std::vector<std::string>& overrides = {});
  /// Same from text; `source` names it in messages.
  static Config from_string(const std::string& yaml_text, const std::string& source,
                            const std::vector<std::string>& overrides = {});

  /// The mapping under `key` (an empty one when absent). Error if present and not a mapping.
  Config child(const std::string& key);
  /// The mappings of the sequence under `key` (empty when absent).
  std::vector<Config> child_list(const std::string& key);
  /// Whether `key` is present in this mapping.
  bool has(const std::string& key) const;
  /// The keys present in this mapping, in file order.
  std::vector<std::string> keys() const;

  /// Reads `key` as T (bool, int, int64_t, uint64_t, double, float, std::string, or a
  /// std::vector of those), `fallback` when absent.
  template <class T>
  T get(const std::string& key, const T& fallback);
  /// Same, and the value (each element for vectors) must satisfy `rule`.
  template <class T, class R>
  T get(const std::string& key, const T& fallback, const Rule<R>& rule);
  /// Reads a key that has no default: absent is an error.
  template <class T>
  T require(const std::string& key);

  /// Consumes `key` without recording it in the resolved tree (a key read only to be dropped:
  /// a retired one, or one an older build wrote for every algorithm); the value, undefined
  /// when absent.
  YAML::Node take(const std::string& key);

  /// The mapping as written (overrides applied), for code that rewrites a file before reading
  /// it (variant expansion); reading through it consumes nothing.
  YAML::Node raw() const { return node_; }

  /// Sets `key` to `value` in this mapping unless the file (or an override) gives it: a
  /// default chosen by another key (e.g. an algorithm preset).
  void set_default(const std::string& key, const YAML::Node& value);

  /// Throws Error for the first key (anywhere in the file) that no reader consumed.
  void finish() const;

  /// "env.goal_radius" for key "goal_radius" of this mapping.
  std::string path_of(const std::string& key) const;
  /// "file:line: path: " prefix used in messages about `key`.
  std::string where(const std::string& key) const;
  /// Throws Error "<where(key)>: <message>".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  /// The resolved tree of the whole file (every value read, defaults included).
  YAML::Node resolved() const;
  /// The resolved tree as YAML text.
  std::string resolved_yaml() const;
  /// The file (or source) name.
  const std::string& source() const;

 private:
  struct Shared;
  Config(std::shared_ptr<Shared> shared, YAML::Node node, YAML::Node resolved, std::string path);
  YAML::Node lookup(const std::string& key) const;
  template <class T>
  T convert(const std::string& key, const YAML::Node& value) const;

  std::shared_ptr<Shared> shared_;
  YAML::Node node_;
  YAML::Node resolved_;
  std::string path_;
};

/// Emits a YAML node as block-style text.
std::string to_yaml_text(const YAML::Node& node);

}  // namespace sacher::core
