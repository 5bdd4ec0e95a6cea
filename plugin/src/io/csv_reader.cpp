#include "flock2/io/csv_reader.hpp"

#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace flock2 {

CsvReader::CsvReader(const std::filesystem::path& path) : path_(path), in_(path) {
  if (!in_) throw std::runtime_error(path.string() + ": cannot open");
  if (!std::getline(in_, text_)) throw std::runtime_error(path.string() + ": empty, no header row");
  line_ = 1;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text_.find(',', start);
    std::string name = text_.substr(start, comma == std::string::npos ? comma : comma - start);
    if (!name.empty() && name.back() == '\r') name.pop_back();
    columns_.push_back(name);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

int CsvReader::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return int(i);
  }
  return -1;
}

int CsvReader::require(std::string_view name) const {
  const int c = column(name);
  if (c < 0) {
    throw std::runtime_error(path_.string() + ": no column '" + std::string(name) +
                             "' (is it a file flock2 wrote?)");
  }
  return c;
}

bool CsvReader::next(std::vector<double>& values) {
  while (std::getline(in_, text_)) {
    ++line_;
    if (text_.empty() || text_ == "\r") continue;
    values.resize(columns_.size());
    const char* p = text_.c_str();
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      char* end = nullptr;
      if (p[0] == 'N' && p[1] == 'A' && (p[2] == ',' || p[2] == '\0' || p[2] == '\r')) {
        values[k] = std::numeric_limits<double>::quiet_NaN();  // "NA": not measured
        end = const_cast<char*>(p + 2);
      } else {
        values[k] = std::strtod(p, &end);
      }
      const bool last = k + 1 == columns_.size();
      const bool row_ends = *end == '\0' || (*end == '\r' && end[1] == '\0');
      const char* problem = end == p            ? (*p == '\0' ? "too few fields" : "not a number")
                            : last && !row_ends ? "too many fields, or text after the number"
                            : !last && *end != ',' ? (row_ends ? "too few fields" : "not a number")
                                                   : nullptr;
      if (problem) {
        throw std::runtime_error(path_.string() + ":" + std::to_string(line_) + ": field " +
                                 std::to_string(k + 1) + " (" + columns_[k] + "): " + problem +
                                 " (expected " + std::to_string(columns_.size()) +
                                 " numbers; is it a file flock2 wrote?)");
      }
      p = end + (last ? 0 : 1);
    }
    return true;
  }
  return false;
}

}  // namespace flock2
