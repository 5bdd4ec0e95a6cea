#include "flock2/io/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "flock2/io/state_stream.hpp"

namespace flock2 {

namespace {

// Creates `path`.partial, empty.
int create(const std::filesystem::path& path) {
  const int fd =
      ::open((path.string() + ".partial").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(path.string() + ": cannot write (" + std::strerror(errno) + ")");
  }
  return fd;
}

// Opens `path`.partial for appending after cutting it to `size` bytes (see the constructor).
int reopen(const std::filesystem::path& path, std::uint64_t size) {
  const std::filesystem::path partial = path.string() + ".partial";
  std::error_code ec;
  if (!std::filesystem::exists(partial) && std::filesystem::exists(path)) {
    std::filesystem::rename(path, partial, ec);
    if (ec) throw std::runtime_error(path.string() + ": cannot reopen (" + ec.message() + ")");
  }
  const auto have = std::filesystem::file_size(partial, ec);
  if (ec || have < size) {
    throw CheckpointError(
        path.string() +
        (ec ? std::string(" is missing") : " has " + std::to_string(have) + " bytes") +
        " where the checkpoint expects at least " + std::to_string(size) +
        ": the run's files were changed after it; run from the start");
  }
  std::filesystem::resize_file(partial, size, ec);
  if (ec) throw std::runtime_error(partial.string() + ": cannot cut back (" + ec.message() + ")");
  const int fd = ::open(partial.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error(path.string() + ": cannot write (" + std::strerror(errno) + ")");
  }
  return fd;
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : CsvWriter(path, std::move(columns), std::nullopt) {}

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns,
                     std::optional<std::uint64_t> resume_at)
    : path_(path),
      fd_(resume_at ? reopen(path, *resume_at) : create(path)),
      columns_(columns.size()) {
  if (resume_at) return;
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
  if (ec)
    throw std::runtime_error(path_.string() + ": cannot rename into place (" + ec.message() + ")");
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
