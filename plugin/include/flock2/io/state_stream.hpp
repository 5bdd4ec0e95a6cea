#pragma once
// The binary stream a run's state is checkpointed through: StateWriter appends values to a byte
// buffer, StateReader reads them back in the same order, refusing to read past the end.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace flock2 {

/// A checkpoint that cannot be used: not a checkpoint, another format version or scene, cut
/// short or corrupt. The message names which and what to do.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Appends values, in the byte order and layout of this machine, to a growing buffer. Each part
/// of a run's state begins with a section tag (four characters), so a reader that gets out of
/// step says where.
class StateWriter {
 public:
  /// Starts a section: its four-character tag.
  void section(const char (&tag)[5]) { append(tag, 4); }
  /// One trivially copyable value (a number, a POD struct), bit for bit.
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&value, sizeof(T));
  }
  /// A vector of trivially copyable values: its length, then its elements.
  template <class T>
  void putVector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    putValues(values);
  }
  /// `count` values of a fixed-size vector type that is safe to copy byte for byte (Eigen's
  /// Vector3d, a quaternion): the count, then the bytes.
  template <class T>
  void putValues(const std::vector<T>& values) {
    put(std::uint64_t(values.size()));
    append(values.data(), values.size() * sizeof(T));
  }
  /// A string: its length, then its bytes.
  void putString(const std::string& s) {
    put(std::uint64_t(s.size()));
    append(s.data(), s.size());
  }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t size) {
    if (size == 0) return;
    const std::size_t at = bytes_.size();
    bytes_.resize(at + size);
    std::memcpy(bytes_.data() + at, data, size);
  }

  std::vector<unsigned char> bytes_;
};

/// Reads what a StateWriter wrote, in the same order. Throws CheckpointError naming `what` (the
/// file) when a read would pass the end (a truncated checkpoint) or a section tag or a length
/// does not match (a corrupt one).
class StateReader {
 public:
  StateReader(const unsigned char* data, std::size_t size, std::string what)
      : data_(data), size_(size), what_(std::move(what)) {}

  /// Reads a section tag and throws unless it is `tag`.
  void section(const char (&tag)[5]) {
    need(4, tag);
    if (std::memcmp(data_ + at_, tag, 4) != 0) {
      throw CheckpointError(what_ + ": corrupt checkpoint: expected section " + tag + " at byte " +
                            std::to_string(at_) + ", found \"" +
                            std::string(reinterpret_cast<const char*>(data_ + at_), 4) +
                            "\"; resume from the other checkpoint or run from the start");
    }
    at_ += 4;
  }
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    need(sizeof(T), "a value");
    std::memcpy(&value, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <class T>
  void get(T& value) {
    value = get<T>();
  }
  /// Reads a vector into `values`; with `expected` set, its length must be that (the state of a
  /// flock of that many birds, say).
  template <class T>
  void getVector(std::vector<T>& values, std::size_t expected = std::size_t(-1)) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto n = get<std::uint64_t>();
    if (expected != std::size_t(-1) && n != expected) {
      throw CheckpointError(what_ + ": corrupt checkpoint: " + std::to_string(n) +
                            " entries where the scene has " + std::to_string(expected));
    }
    if (n > (size_ - at_) / sizeof(T)) need(std::size_t(-1), "a list");
    values.resize(std::size_t(n));
    copyOut(values.data(), std::size_t(n) * sizeof(T));
  }
  /// Reads what putValues() wrote into `values`, whose length it must have.
  template <class T>
  void getValues(std::vector<T>& values) {
    const auto n = get<std::uint64_t>();
    if (n != values.size()) {
      throw CheckpointError(what_ + ": corrupt checkpoint: " + std::to_string(n) +
                            " entries where the scene has " + std::to_string(values.size()));
    }
    need(values.size() * sizeof(T), "a list");
    copyOut(static_cast<void*>(values.data()), values.size() * sizeof(T));
  }
  std::string getString() {
    const auto n = get<std::uint64_t>();
    if (n > size_ - at_) need(std::size_t(-1), "a string");
    std::string s(reinterpret_cast<const char*>(data_ + at_), std::size_t(n));
    at_ += std::size_t(n);
    return s;
  }
  /// Throws unless every byte was read (a reader and writer out of step).
  void expectEnd() const {
    if (at_ != size_) {
      throw CheckpointError(what_ + ": corrupt checkpoint: " + std::to_string(size_ - at_) +
                            " bytes left over after the last section");
    }
  }
  /// Bytes not read yet.
  std::size_t remaining() const { return size_ - at_; }
  /// The file (or other source) named in errors.
  const std::string& what() const { return what_; }

 private:
  void need(std::size_t n, const char* reading) const {
    if (n > size_ - at_) {
      throw CheckpointError(what_ + ": truncated checkpoint: it ends at byte " +
                            std::to_string(size_) + " while reading " + reading +
                            "; resume from the other checkpoint or run from the start");
    }
  }
  // Copies the next `size` bytes to `out` (checked by the caller); an empty list (whose data()
  // may be null) copies nothing.
  void copyOut(void* out, std::size_t size) {
    if (size == 0) return;
    std::memcpy(out, data_ + at_, size);
    at_ += size;
  }

  const unsigned char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  std::string what_;
};

}  // namespace flock2
