#include "sacher/experiments/metrics.h"

#include <algorithm>
#include <cstdio>

#include "sacher/core/check.h"

namespace sacher::experiments {

void EpochRecord::add(const std::string& group, const std::string& name, double value) {
  const bool plain = group == "time" || group == "losses";
  const std::string column = plain ? name : group + "_" + name;
  for (const auto& e : entries_)
    SACHER_CHECK(e.column != column, "epoch record: column " << column << " added twice");
  entries_.push_back({group, name, column, value});
}

std::vector<std::string> EpochRecord::columns() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.column);
  return out;
}

std::vector<double> EpochRecord::values() const {
  std::vector<double> out;
  for (const auto& e : entries_) out.push_back(e.value);
  return out;
}

std::vector<std::pair<std::string, double>> EpochRecord::tags() const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& e : entries_) out.emplace_back(e.group + "/" + e.name, e.value);
  return out;
}

double EpochRecord::get(const std::string& column) const {
  for (const auto& e : entries_)
    if (e.column == column) return e.value;
  SACHER_CHECK(false, "epoch record: no column " << column);
}

std::string EpochRecord::line(const std::vector<std::string>& groups) const {
  std::string out;
  char buf[64];
  for (const auto& e : entries_) {
    if (!groups.empty() && std::find(groups.begin(), groups.end(), e.group) == groups.end())
      continue;
    std::snprintf(buf, sizeof buf, "%.4g", e.value);
    out += (out.empty() ? "" : ", ") + e.column + " " + buf;
  }
  return out;
}

}  // namespace sacher::experiments
