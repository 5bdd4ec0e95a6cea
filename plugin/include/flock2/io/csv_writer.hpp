#pragma once
// CSV files with a header row, written row by row and flushed whole.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace flock2 {

/// Writes a CSV file: one header row of column names (units in the names, e.g. "speed_mps"),
/// then rows of numbers. The file is written as `<path>.partial` and renamed to `path` by
/// close() (or the destructor), so a finished file is always complete. Rows collect in a buffer
/// that reaches the file only as whole lines (one write(2) per flush), so a killed run leaves a
/// .partial file that parses up to its last flushed row. Throws std::runtime_error if the file
/// cannot be opened or written.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns);
  /// With `resume_at` set, continues a file an earlier run of the same columns wrote: its
  /// `<path>.partial` (or `path`, renamed back to `<path>.partial`) is cut to `resume_at` bytes
  /// (where the rows stood when that run's checkpoint was written) and rows are appended from
  /// there; no header is written. Throws CheckpointError when the file is missing or shorter.
  /// Without it, as the constructor above.
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns,
            std::optional<std::uint64_t> resume_at);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Appends one row; `values` must have one entry per column. Integers print exactly;
  /// other values with 10 significant digits.
  void row(std::initializer_list<double> values);
  void row(const std::vector<double>& values);
  /// Writes the buffered rows to the file (also done when the buffer passes 1 MB and on close).
  void flush();
  /// Flushes, closes and renames the file to its final name. Idempotent.
  void close();
  std::size_t columns() const { return columns_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_;
  std::size_t columns_;
  std::string buffer_;
};

}  // namespace flock2
