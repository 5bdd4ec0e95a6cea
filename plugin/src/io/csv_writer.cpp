#include "flock2/io/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace flock2 {

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : path_(path),
      fd_(::open((path.string() + ".partial").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC,
                 0644)),
      columns_(columns.size()) {
  if (fd_ < 0) {
    throw std::runtime_error(path.string() + ": cannot write (" + std::strerror(errno) + ")");
  }
  for (const std::string& c : columns) buffer_ += (buffer_.empty() ? "" : ",") + c;
  buffer_ += '\n';
  flush();
}

CsvWriter::~CsvWriter() {
  try {
    close();
  } catch (...) {
  }
}

void CsvWriter::close() {
  if (fd_ < 0) return;
  flush();
  ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  std::filesystem::rename(path_.string() + ".partial", path_, ec);
  if (ec) throw std::runtime_error(path_.string() + ": cannot rename into place (" + ec.message() + ")");
}

void CsvWriter::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error(path_.string() + ": write failed (" + std::strerror(errno) + ")");
    }
    done += std::size_t(n);
  }
  buffer_.clear();
}

void CsvWriter::row(std::initializer_list<double> values) {
  row(std::vector<double>(values));
}

void CsvWriter::row(const std::vector<double>& values) {
  assert(values.size() == columns_ && "CsvWriter::row: one value per column");
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v)) {
      std::snprintf(buf, sizeof buf, "NA");  // not measured; read back as NaN
    } else if (v == std::floor(v) && std::abs(v) < 1e15) {
      std::snprintf(buf, sizeof buf, "%.0f", v);
    } else {
      std::snprintf(buf, sizeof buf, "%.10g", v);
    }
    if (i) buffer_ += ',';
    buffer_ += buf;
  }
  buffer_ += '\n';
  if (buffer_.size() > (1u << 20)) flush();
}

}  // namespace flock2
