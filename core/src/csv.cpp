#include "sacher/core/csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/files.h"

namespace sacher::core {

namespace {
std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string field; std::getline(ss, field, ',');) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
std::string join(const std::vector<std::string>& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
  return out;
}
}  // namespace

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {}

void CsvWriter::resume(size_t rows) {
  lines_.clear();
  if (rows == 0) return;
  const CsvTable table = read_csv(path_);
  // A file written by an earlier version may lack columns added at the end since: its rows
  // keep their values and read "nan" in the new columns.
  const bool prefix = table.columns.size() <= columns_.size() &&
                      std::equal(table.columns.begin(), table.columns.end(), columns_.begin());
  SACHER_CHECK(prefix, path_ << ": cannot resume, the header differs from this version's columns");
  std::string padding;
  for (size_t i = table.columns.size(); i < columns_.size(); ++i) padding += ",nan";
  SACHER_CHECK(table.rows.size() >= rows, path_ << ": cannot resume, it has " << table.rows.size()
                                                << " rows and the checkpoint expects " << rows);
  std::stringstream text(read_file(path_));
  std::string line;
  std::getline(text, line);  // header
  for (size_t i = 0; i < rows && std::getline(text, line); ++i) lines_.push_back(line + padding);
  std::string content = join(columns_) + "\n";
  for (const auto& l : lines_) content += l + "\n";
  write_file_atomic(path_, content);
}

void CsvWriter::append(const std::vector<double>& values) {
  SACHER_DEMAND(values.size() == columns_.size(), path_ << ": row has " << values.size()
                                                        << " values for " << columns_.size()
                                                        << " columns");
  std::vector<std::string> fields;
  fields.reserve(values.size());
  for (double v : values) fields.push_back(format_number(v));
  lines_.push_back(join(fields));
  std::string content = join(columns_) + "\n";
  for (const auto& l : lines_) content += l + "\n";
  write_file_atomic(path_, content);
}

size_t CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  SACHER_CHECK(false, path << ": no column '" << name << "'");
}

CsvTable read_csv(const std::string& path) {
  CsvTable table;
  table.path = path;
  std::stringstream text(read_file(path));
  std::string line;
  SACHER_CHECK(std::getline(text, line), path << ": empty CSV file, expected a header");
  table.columns = split_line(line);
  for (size_t n = 2; std::getline(text, line); ++n) {
    if (line.empty()) continue;
    const auto fields = split_line(line);
    SACHER_CHECK(fields.size() == table.columns.size(), path << ":" << n << ": " << fields.size()
                                                             << " fields, expected "
                                                             << table.columns.size());
    std::vector<double> row;
    for (const auto& f : fields) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      row.push_back(end != f.c_str() && *end == '\0' ? v : std::nan(""));
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace sacher::core
