#include "sacher/core/config.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "sacher/core/check.h"

namespace sacher::core {

struct Config::Shared {
  std::string source;
  YAML::Node root;
  YAML::Node resolved_root;
  std::set<std::string> consumed;    // key paths read as values or as containers
  std::set<std::string> overridden;  // key paths set from the command line
};

namespace {

template <class T>
struct TypeName;
#define SACHER_TYPE_NAME(T, one, many)          \
  template <>                                   \
  struct TypeName<T> {                          \
    static constexpr const char* value = one;   \
    static constexpr const char* plural = many; \
  };
SACHER_TYPE_NAME(bool, "a boolean (true/false)", "booleans")
SACHER_TYPE_NAME(int, "an integer", "integers")
SACHER_TYPE_NAME(int64_t, "an integer", "integers")
SACHER_TYPE_NAME(uint64_t, "a non-negative integer", "non-negative integers")
SACHER_TYPE_NAME(double, "a number", "numbers")
SACHER_TYPE_NAME(float, "a number", "numbers")
SACHER_TYPE_NAME(std::string, "a string", "strings")
SACHER_TYPE_NAME(std::vector<double>, "a list of numbers", "lists of numbers")
#undef SACHER_TYPE_NAME

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {
  using Element = T;
};

std::string node_text(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "an undefined value";
}

bool is_index(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

void apply_override(YAML::Node root, const std::string& source, const std::string& text,
                    std::set<std::string>& overridden) {
  const auto eq = text.find('=');
  SACHER_CHECK(eq != std::string::npos && eq > 0,
               source << ": override '" << text << "': expected key.path=value");
  const std::string key_path = text.substr(0, eq);
  const std::string value_text = text.substr(eq + 1);
  SACHER_CHECK(!value_text.empty(), source << ": override '" << text << "': the value is empty");
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    SACHER_CHECK(false, source << ": override '" << text << "': malformed value: " << e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(key_path);
  for (std::string part; std::getline(ss, part, '.');) {
    SACHER_CHECK(!part.empty(), source << ": override '" << text << "': empty key in the path");
    parts.push_back(part);
  }
  YAML::Node cur;
  cur.reset(root);
  std::string path;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (cur.IsSequence()) {
      SACHER_CHECK(is_index(part) && std::stoul(part) < cur.size(),
                   source << ": override '" << text << "': " << path << " is a list; '" << part
                          << "' is not an index below " << cur.size());
      YAML::Node next = cur[std::stoul(part)];
      cur.reset(next);
      path += "[" + part + "]";
      continue;
    }
    SACHER_CHECK(cur.IsMap() || cur.IsNull(),
                 source << ": override '" << text << "': " << path << " is not a mapping");
    path += (path.empty() ? "" : ".") + part;
    if (!cur[part] || cur[part].IsNull()) cur[part] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[part];
    cur.reset(next);
  }
  const std::string& last = parts.back();
  if (cur.IsSequence()) {
    SACHER_CHECK(is_index(last) && std::stoul(last) < cur.size(),
                 source << ": override '" << text << "': " << path << " is a list; '" << last
                        << "' is not an index below " << cur.size());
    cur[std::stoul(last)] = value;
    path += "[" + last + "]";
  } else {
    SACHER_CHECK(cur.IsMap() || cur.IsNull(),
                 source << ": override '" << text << "': " << path << " is not a mapping");
    cur[last] = value;
    path += (path.empty() ? "" : ".") + last;
  }
  overridden.insert(path);
}

}  // namespace

std::string rule_number(double value) {
  // The shortest %g form that reads back to the same double, plain digits preferred to an
  // exponent unless they are much longer: "0.0003", "-20", "1e-06".
  std::string best;
  int best_cost = 1 << 30;
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) != value) continue;
    const std::string text = buf;
    const int cost = static_cast<int>(text.size()) + (text.find('e') != std::string::npos ? 3 : 0);
    if (cost < best_cost) best = text, best_cost = cost;
  }
  return best;
}

Rule<std::string> one_of(std::vector<std::string> choices) {
  std::string words = "one of {";
  for (size_t i = 0; i < choices.size(); ++i) words += (i ? ", " : "") + choices[i];
  words += "}";
  return {[choices](const std::string& v) {
            for (const auto& c : choices)
              if (c == v) return true;
            return false;
          },
          words};
}

Config Config::load_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  SACHER_CHECK(in.good(), path << ": cannot open the config file (missing or unreadable)");
  std::stringstream text;
  text << in.rdbuf();
  return from_string(text.str(), path, overrides);
}

Config Config::from_string(const std::string& yaml_text, const std::string& source,
                           const std::vector<std::string>& overrides) {
  auto shared = std::make_shared<Shared>();
  shared->source = source;
  try {
    shared->root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    SACHER_CHECK(false, source << ":" << e.mark.line + 1 << ": malformed YAML: " << e.msg);
  }
  if (shared->root.IsNull()) shared->root = YAML::Node(YAML::NodeType::Map);
  SACHER_CHECK(shared->root.IsMap(), source << ": expected a mapping of keys at the top level, got "
                                            << node_text(shared->root));
  for (const auto& o : overrides) apply_override(shared->root, source, o, shared->overridden);
  shared->resolved_root = YAML::Node(YAML::NodeType::Map);
  return Config(shared, shared->root, shared->resolved_root, "");
}

Config::Config(std::shared_ptr<Shared> shared, YAML::Node node, YAML::Node resolved,
               std::string path)
    : shared_(std::move(shared)), path_(std::move(path)) {
  node_.reset(node);
  resolved_.reset(resolved);
}

std::string Config::path_of(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string Config::where(const std::string& key) const {
  const std::string path = path_of(key);
  std::string line;
  if (shared_->overridden.count(path)) {
    line = " (--set " + path + ")";
  } else {
    YAML::Node value = lookup(key);
    const YAML::Mark mark = (value && !value.Mark().is_null()) ? value.Mark() : node_.Mark();
    if (!mark.is_null()) line = ":" + std::to_string(mark.line + 1);
  }
  return shared_->source + line + ": " + (path.empty() ? std::string("(top level)") : path);
}

void Config::fail(const std::string& key, const std::string& message) const {
  throw Error(where(key) + ": " + message);
}

YAML::Node Config::lookup(const std::string& key) const {
  if (!node_.IsMap()) return YAML::Node();
  const YAML::Node& const_node = node_;
  return const_node[key];
}

bool Config::has(const std::string& key) const {
  YAML::Node v = lookup(key);
  return v.IsDefined();
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap())
    for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

Config Config::child(const std::string& key) {
  YAML::Node value = lookup(key);
  const std::string path = path_of(key);
  shared_->consumed.insert(path);
  if (!resolved_[key] || !resolved_[key].IsMap()) resolved_[key] = YAML::Node(YAML::NodeType::Map);
  YAML::Node resolved_child = resolved_[key];
  if (!value.IsDefined() || value.IsNull()) {
    return Config(shared_, YAML::Node(YAML::NodeType::Map), resolved_child, path);
  }
  if (!value.IsMap()) fail(key, "expected a mapping of keys, got " + node_text(value));
  return Config(shared_, value, resolved_child, path);
}

std::vector<Config> Config::child_list(const std::string& key) {
  YAML::Node value = lookup(key);
  const std::string path = path_of(key);
  shared_->consumed.insert(path);
  std::vector<Config> out;
  resolved_[key] = YAML::Node(YAML::NodeType::Sequence);
  if (!value.IsDefined() || value.IsNull()) return out;
  if (!value.IsSequence()) fail(key, "expected a list of mappings, got " + node_text(value));
  YAML::Node resolved_list = resolved_[key];
  for (size_t i = 0; i < value.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    shared_->consumed.insert(item_path);
    YAML::Node item = value[i];
    if (!item.IsMap())
      throw Error(where(key) + "[" + std::to_string(i) + "]: expected a mapping, got " +
                  node_text(item));
    resolved_list.push_back(YAML::Node(YAML::NodeType::Map));
    out.push_back(Config(shared_, item, resolved_list[i], item_path));
  }
  return out;
}

template <class T>
T Config::convert(const std::string& key, const YAML::Node& value) const {
  if constexpr (IsVector<T>::value) {
    using E = typename IsVector<T>::Element;
    if (!value.IsSequence())
      fail(key,
           std::string("expected a list of ") + TypeName<E>::plural + ", got " + node_text(value));
    T out;
    for (size_t i = 0; i < value.size(); ++i)
      out.push_back(convert<E>(key + "[" + std::to_string(i) + "]", value[i]));
    return out;
  } else {
    if (!value.IsScalar())
      fail(key, std::string("expected ") + TypeName<T>::value + ", got " + node_text(value));
    if constexpr (std::is_unsigned_v<T> && !std::is_same_v<T, bool>) {
      if (!value.Scalar().empty() && value.Scalar()[0] == '-')
        fail(key, std::string("expected ") + TypeName<T>::value + ", got " + node_text(value));
    }
    try {
      return value.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, std::string("expected ") + TypeName<T>::value + ", got " + node_text(value));
    }
  }
}

namespace {
// A value as the resolved tree records it: numbers in the shortest text that reads back to the
// same double ("0.0003", not "0.00029999999999999997").
template <class T>
YAML::Node resolved_node(const T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    return YAML::Node(rule_number(static_cast<double>(value)));
  } else if constexpr (IsVector<T>::value) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& v : value) list.push_back(resolved_node(v));
    return list;
  } else {
    return YAML::Node(value);
  }
}
}  // namespace

template <class T>
T Config::get(const std::string& key, const T& fallback) {
  YAML::Node value = lookup(key);
  shared_->consumed.insert(path_of(key));
  T out = (value.IsDefined() && !value.IsNull()) ? convert<T>(key, value) : fallback;
  resolved_[key] = resolved_node(out);
  return out;
}

template <class T, class R>
T Config::get(const std::string& key, const T& fallback, const Rule<R>& rule) {
  T out = get<T>(key, fallback);
  auto check_one = [&](const R& v) {
    if (!rule.ok(v)) {
      std::ostringstream got;
      got << v;
      fail(key, "expected " + rule.expected + ", got " + got.str());
    }
  };
  if constexpr (IsVector<T>::value) {
    for (const auto& v : out) check_one(v);
  } else {
    check_one(out);
  }
  return out;
}

template <class T>
T Config::require(const std::string& key) {
  YAML::Node value = lookup(key);
  if (!value.IsDefined() || value.IsNull()) fail(key, "this key is required");
  return get<T>(key, T{});
}

YAML::Node Config::take(const std::string& key) {
  shared_->consumed.insert(path_of(key));
  return lookup(key);
}

void Config::set_default(const std::string& key, const YAML::Node& value) {
  if (has(key) && !lookup(key).IsNull()) return;
  node_[key] = value;
}

void Config::finish() const {
  // Walk the whole file: every key must have been consumed by some reader.
  std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& map,
                                                                        const std::string& prefix) {
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      if (!shared_->consumed.count(path)) {
        std::string line;
        if (shared_->overridden.count(path)) {
          line = " (--set " + path + ")";
        } else if (!kv.first.Mark().is_null()) {
          line = ":" + std::to_string(kv.first.Mark().line + 1);
        }
        throw Error(shared_->source + line + ": " + path + ": unknown key" +
                    (prefix.empty() ? std::string("") : " in " + prefix));
      }
      const YAML::Node& value = kv.second;
      if (value.IsMap()) walk(value, path);
      if (value.IsSequence()) {
        for (size_t i = 0; i < value.size(); ++i) {
          const std::string item = path + "[" + std::to_string(i) + "]";
          if (value[i].IsMap() && shared_->consumed.count(item)) walk(value[i], item);
        }
      }
    }
  };
  walk(shared_->root, "");
}

YAML::Node Config::resolved() const { return shared_->resolved_root; }
std::string Config::resolved_yaml() const { return to_yaml_text(shared_->resolved_root); }
const std::string& Config::source() const { return shared_->source; }

namespace {
// yaml-cpp writes a double with 17 significant digits (0.064 as 0.064000000000000001): each
// scalar written as a decimal fraction is rewritten in the shortest form that reads back to
// the same double (rule_number). Integers and other text are left as they are.
bool is_decimal_fraction(const std::string& s) {
  static const std::regex pattern(R"(-?[0-9]+\.[0-9]+([eE][-+]?[0-9]+)?|-?[0-9]+[eE][-+]?[0-9]+)");
  return std::regex_match(s, pattern);
}
YAML::Node shortest_numbers(const YAML::Node& node) {
  if (node.IsScalar()) {
    if (node.Tag() == "!" || !is_decimal_fraction(node.Scalar())) return node;  // "!": quoted
    return YAML::Node(rule_number(std::strtod(node.Scalar().c_str(), nullptr)));
  }
  if (node.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& item : node) out.push_back(shortest_numbers(item));
    if (node.Style() == YAML::EmitterStyle::Flow) out.SetStyle(YAML::EmitterStyle::Flow);
    return out;
  }
  if (node.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& kv : node) out[kv.first] = shortest_numbers(kv.second);
    if (node.Style() == YAML::EmitterStyle::Flow) out.SetStyle(YAML::EmitterStyle::Flow);
    return out;
  }
  return node;
}
}  // namespace

std::string to_yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetIndent(2);
  out.SetSeqFormat(YAML::Flow);
  out << shortest_numbers(node);
  return std::string(out.c_str()) + "\n";
}

#define SACHER_CONFIG_TYPE(T)                                                                     \
  template T Config::get<T>(const std::string&, const T&);                                        \
  template T Config::require<T>(const std::string&);                                              \
  template std::vector<T> Config::get<std::vector<T>>(const std::string&, const std::vector<T>&); \
  template std::vector<T> Config::require<std::vector<T>>(const std::string&);
SACHER_CONFIG_TYPE(bool)
SACHER_CONFIG_TYPE(int)
SACHER_CONFIG_TYPE(int64_t)
SACHER_CONFIG_TYPE(uint64_t)
SACHER_CONFIG_TYPE(double)
SACHER_CONFIG_TYPE(float)
SACHER_CONFIG_TYPE(std::string)
#undef SACHER_CONFIG_TYPE
// Lists of number lists (obstacles as [[x, y, r], ...]).
template std::vector<std::vector<double>> Config::get<std::vector<std::vector<double>>>(
    const std::string&, const std::vector<std::vector<double>>&);

#define SACHER_CONFIG_RULE(T)                                                 \
  template T Config::get<T, T>(const std::string&, const T&, const Rule<T>&); \
  template std::vector<T> Config::get<std::vector<T>, T>(const std::string&,  \
                                                         const std::vector<T>&, const Rule<T>&);
SACHER_CONFIG_RULE(int)
SACHER_CONFIG_RULE(int64_t)
SACHER_CONFIG_RULE(uint64_t)
SACHER_CONFIG_RULE(double)
SACHER_CONFIG_RULE(float)
SACHER_CONFIG_RULE(std::string)
#undef SACHER_CONFIG_RULE

}  // namespace sacher::core
