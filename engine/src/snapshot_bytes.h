#pragma once
// Little-endian byte streams for snapshots. Doubles travel as their bit patterns, so a value read
// back is the very value written, sign of zero and all.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tumble/error.h"
#include "tumble/math.h"

namespace tumble::detail {

/// FNV-1a, 64 bits: each byte goes through an invertible step, so any single changed byte
/// changes the hash.
inline std::uint64_t fnv1a64(const std::byte* data, std::size_t size) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<std::uint64_t>(data[i]);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

class ByteWriter {
public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<std::byte>(v)); }
  void u32(std::uint32_t v) { little(v, 4); }
  void u64(std::uint64_t v) { little(v, 8); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void vec3(const Vec3& v) {
    for (int i = 0; i < 3; ++i) f64(v[i]);
  }
  void quat(const Quat& q) {
    f64(q.w());
    f64(q.x());
    f64(q.y());
    f64(q.z());
  }
  void pose(const Pose& p) {
    vec3(p.position);
    quat(p.orientation);
  }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    for (char c : s) u8(static_cast<std::uint8_t>(c));
  }
  std::vector<std::byte>& bytes() { return bytes_; }

private:
  void little(std::uint64_t v, int count) {
    for (int i = 0; i < count; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::byte> bytes_;
};

/// Reads what ByteWriter wrote. Running out of bytes throws tumble::Error "SOURCE: truncated at
/// byte N ...", N being where the data ends, counted from the start of the file (`base` is where
/// these bytes begin in it).
class ByteReader {
public:
  ByteReader(const std::byte* data, std::size_t size, std::size_t base, std::string source)
      : data_(data), size_(size), base_(base), source_(std::move(source)) {}

  /// Names what is being read, for the truncation message.
  void section(std::string what) { section_ = std::move(what); }
  const std::string& source() const { return source_; }
  std::size_t offset() const { return base_ + pos_; }
  std::size_t remaining() const { return size_ - pos_; }

  std::uint8_t u8() {
    need(1);
    return static_cast<std::uint8_t>(data_[pos_++]);
  }
  std::uint32_t u32() { return static_cast<std::uint32_t>(little(4)); }
  std::uint64_t u64() { return little(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  bool boolean() {
    const std::uint8_t v = u8();
    if (v > 1) fail("a flag must be 0 or 1, not " + std::to_string(v));
    return v == 1;
  }
  Vec3 vec3() {
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = f64();
    return v;
  }
  Quat quat() {
    const double w = f64(), x = f64(), y = f64(), z = f64();
    return Quat(w, x, y, z);
  }
  Pose pose() {
    Pose p;
    p.position = vec3();
    p.orientation = quat();
    return p;
  }
  std::string str() {
    const std::size_t length = count(1);
    std::string s(length, '\0');
    for (char& c : s) c = static_cast<char>(u8());
    return s;
  }
  /// A u32 element count, refused when even `minBytesEach` per element cannot fit in what is
  /// left: a corrupt count must not allocate gigabytes before the truncation is noticed.
  std::size_t count(std::size_t minBytesEach) {
    const std::size_t n = u32();
    if (n > remaining() / minBytesEach) {
      truncated(n * minBytesEach, "a count of " + std::to_string(n));
    }
    return n;
  }
  /// Throws "SOURCE: SECTION: reason".
  [[noreturn]] void fail(const std::string& reason) const {
    throw Error(source_ + ": " + (section_.empty() ? "" : section_ + ": ") + reason);
  }

private:
  void need(std::size_t n) {
    if (n > remaining()) truncated(n, "");
  }
  [[noreturn]] void truncated(std::size_t wanted, const std::string& what) const {
    throw Error(source_ + ": truncated at byte " + std::to_string(base_ + size_) + " (" +
                (section_.empty() ? std::string() : section_ + ": ") +
                (what.empty() ? "" : what + ", ") + "byte " + std::to_string(offset()) +
                " on needs " + std::to_string(wanted) + " bytes, " + std::to_string(remaining()) +
                " remain)");
  }
  std::uint64_t little(int count) {
    need(static_cast<std::size_t>(count));
    std::uint64_t v = 0;
    for (int i = 0; i < count; ++i) v |= static_cast<std::uint64_t>(data_[pos_++]) << (8 * i);
    return v;
  }

  const std::byte* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::size_t base_;
  std::string source_;
  std::string section_;
};

}  // namespace tumble::detail
