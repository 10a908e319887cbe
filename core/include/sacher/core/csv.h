#pragma once
// CSV metrics: a table of named columns, rows kept in memory and the whole file rewritten
// atomically after each append, so a crash never leaves a torn line. Numbers are written
// with up to 10 significant digits ("%.10g"), identical on every run with the same values.
#include <string>
#include <vector>

namespace sacher::core {

/// One table with fixed columns, stored at `path`.
class CsvWriter {
 public:
  /// `columns` are the header; nothing is written until the first append.
  CsvWriter(std::string path, std::vector<std::string> columns);
  /// Keeps the first `rows` rows of an existing file with the same header (resume); a header
  /// that is a prefix of `columns` (an earlier version's file) is extended, its rows reading
  /// "nan" in the new columns. Throws Error when the file has another header or fewer rows.
  void resume(size_t rows);
  /// Appends one row (one value per column) and rewrites the file atomically.
  void append(const std::vector<double>& values);
  const std::vector<std::string>& columns() const { return columns_; }
  size_t rows() const { return lines_.size(); }

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::vector<std::string> lines_;
};

/// A parsed CSV file: header and numeric rows (fields that are not numbers read as NaN).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// The index of `name`; throws Error naming the file when absent.
  size_t column(const std::string& name) const;
  std::string path;
};

/// Reads a CSV written by CsvWriter; throws Error naming the file on a malformed line.
CsvTable read_csv(const std::string& path);
/// Formats one number as CsvWriter does.
std::string format_number(double value);

}  // namespace sacher::core
