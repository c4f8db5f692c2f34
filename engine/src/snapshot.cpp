#include "tumble/snapshot.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "snapshot_bytes.h"
#include "snapshot_codec.h"
#include "tumble/error.h"

namespace tumble {
namespace {

constexpr std::array<char, 8> kMagic = {'T', 'U', 'M', 'B', 'S', 'N', 'A', 'P'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 8;  // magic, version, payload length, checksum
constexpr std::uint64_t kMaxPayloadBytes = kMaxSnapshotBytes - kHeaderBytes;

struct Header {
  std::uint64_t length = 0;
  std::uint64_t checksum = 0;
};

// Magic, version and a declared length within kMaxSnapshotBytes; `bytes` may hold just the header.
Header readHeader(std::span<const std::byte> bytes, const std::string& source) {
  detail::ByteReader header(bytes.data(), bytes.size(), 0, source);
  header.section("header");
  if (bytes.size() < kMagic.size() ||
      std::memcmp(bytes.data(), kMagic.data(), kMagic.size()) != 0) {
    if (bytes.size() < kMagic.size() &&
        std::memcmp(bytes.data(), kMagic.data(), bytes.size()) == 0) {
      throw Error(source + ": truncated at byte " + std::to_string(bytes.size()) +
                  " (the magic needs " + std::to_string(kMagic.size()) + " bytes)");
    }
    header.fail("bad magic: not a Tumble snapshot (it starts with \"TUMBSNAP\")");
  }
  for (std::size_t i = 0; i < kMagic.size(); ++i) header.u8();
  const std::uint32_t version = header.u32();
  if (version != kSnapshotVersion) {
    header.fail("unsupported version " + std::to_string(version) + " (this library reads version " +
                std::to_string(kSnapshotVersion) + ")");
  }
  Header h;
  h.length = header.u64();
  h.checksum = header.u64();
  if (h.length > kMaxPayloadBytes) {
    header.fail("payload length = " + std::to_string(h.length) + ": a snapshot holds at most " +
                std::to_string(kMaxSnapshotBytes) + " bytes in all");
  }
  return h;
}

[[noreturn]] void throwTruncated(const std::string& source, std::uint64_t size,
                                 std::uint64_t length) {
  throw Error(source + ": truncated at byte " + std::to_string(size) + " (the header promises " +
              std::to_string(length) + " payload bytes, " + std::to_string(size - kHeaderBytes) +
              " follow)");
}

[[noreturn]] void throwTrailing(const std::string& source, std::uint64_t extra,
                                std::uint64_t length) {
  throw Error(source + ": header: " + std::to_string(extra) +
              " unexpected bytes after the payload's " + std::to_string(length));
}

void restoreFrom(World& world, std::span<const std::byte> bytes, const std::string& source) {
  const Header header = readHeader(bytes, source);
  const std::size_t available = bytes.size() - kHeaderBytes;
  if (header.length > available) throwTruncated(source, bytes.size(), header.length);
  if (header.length < available) throwTrailing(source, available - header.length, header.length);
  const std::byte* payload = bytes.data() + kHeaderBytes;
  if (detail::fnv1a64(payload, header.length) != header.checksum) {
    throw Error(source + ": header: checksum mismatch: the payload is corrupt");
  }
  detail::ByteReader in(payload, header.length, kHeaderBytes, source);
  detail::SnapshotCodec::decodeInto(world, in);
}

std::string describe(const std::filesystem::path& file) {
  return "snapshot '" + file.string() + "'";
}

std::string systemError(int error) { return std::generic_category().message(error); }

const char* fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

class FileDescriptor {
public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() { close(); }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  /// Closes now and reports whether that succeeded (a failed close can mean lost data).
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return fd < 0 || ::close(fd) == 0;
  }

private:
  int fd_;
};

// Reads until `size` bytes or the end of the file; returns how many were read.
std::size_t readUpTo(int fd, std::byte* data, std::size_t size, const std::string& source) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(source + ": read error (" + systemError(errno) + ")");
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  return done;
}

// The file's bytes, read no further than its header allows: a file that claims or grows to
// gigabytes costs no more memory than kMaxSnapshotBytes, and nothing but a regular file is opened,
// so a FIFO or a device cannot block or feed the read forever.
std::vector<std::byte> readSnapshotFile(const std::filesystem::path& file,
                                        const std::string& source) {
  struct stat status {};
  if (::stat(file.c_str(), &status) != 0) {
    throw Error(source + ": cannot be opened for reading (" + systemError(errno) + ")");
  }
  if (!S_ISREG(status.st_mode)) {
    throw Error(source + ": cannot be opened for reading: it is " + fileKind(status.st_mode) +
                ", not a regular file");
  }
  // Non-blocking, so that a FIFO put there since the check cannot hold the open; fstat then sees
  // it.
  FileDescriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0)
    throw Error(source + ": cannot be opened for reading (" + systemError(errno) + ")");
  if (::fstat(fd.get(), &status) != 0 || !S_ISREG(status.st_mode)) {
    throw Error(source + ": cannot be opened for reading: it stopped being a regular file");
  }

  std::vector<std::byte> bytes(kHeaderBytes);
  bytes.resize(readUpTo(fd.get(), bytes.data(), kHeaderBytes, source));
  const Header header = readHeader(bytes, source);
  const std::size_t total = kHeaderBytes + static_cast<std::size_t>(header.length);
  bytes.resize(total + 1);  // one byte more tells a longer file apart
  const std::size_t got =
      kHeaderBytes + readUpTo(fd.get(), bytes.data() + kHeaderBytes, header.length + 1, source);
  if (got < total) throwTruncated(source, got, header.length);
  if (got > total) {
    const auto size =
        ::fstat(fd.get(), &status) == 0 ? static_cast<std::uint64_t>(status.st_size) : got;
    throwTrailing(source, std::max<std::uint64_t>(size, got) - total, header.length);
  }
  bytes.resize(total);
  return bytes;
}

// saveSnapshot replaces only a regular file (or creates one): a directory, a device, a FIFO or a
// symbolic link at the path is someone else's, and a rename over it would destroy it.
void requireReplaceable(const std::filesystem::path& file, const std::string& source) {
  struct stat status {};
  if (::lstat(file.c_str(), &status) != 0) {
    if (errno == ENOENT) return;
    throw Error(source + ": cannot be written (" + systemError(errno) + ")");
  }
  if (!S_ISREG(status.st_mode)) {
    throw Error(source + ": cannot be written: it is " + std::string(fileKind(status.st_mode)) +
                ", not a regular file, and is left as it is");
  }
}

// A file beside `file` that did not exist before (O_EXCL), so that no other file, an older
// temporary included, is ever truncated or renamed. Created with mode 0666 less the umask, as an
// ordinary new file is.
std::filesystem::path createTemporaryBeside(const std::filesystem::path& file, int& fd,
                                            const std::string& source) {
  static thread_local std::mt19937_64 random{std::random_device{}() ^
                                             static_cast<std::uint64_t>(::getpid())};
  int error = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".partial-%016llx",
                  static_cast<unsigned long long>(random()));
    std::filesystem::path temporary = file;
    temporary += suffix;
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return temporary;
    error = errno;
    if (error != EEXIST) break;
  }
  throw Error(source + ": cannot be written (cannot create a temporary file beside it: " +
              systemError(error) + ")");
}

void writeAll(int fd, const std::vector<std::byte>& bytes, const std::string& source) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw Error(source + ": cannot be written (" + systemError(n < 0 ? errno : EIO) + ")");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::vector<std::byte> saveSnapshot(const World& world) {
  detail::ByteWriter payload;
  detail::SnapshotCodec::encode(world, payload);
  const std::vector<std::byte>& body = payload.bytes();
  if (body.size() > kMaxPayloadBytes) {
    throw Error("snapshot: the world's state needs " + std::to_string(body.size() + kHeaderBytes) +
                " bytes, more than the " + std::to_string(kMaxSnapshotBytes) +
                " a snapshot may hold");
  }
  detail::ByteWriter out;
  for (char c : kMagic) out.u8(static_cast<std::uint8_t>(c));
  out.u32(kSnapshotVersion);
  out.u64(body.size());
  out.u64(detail::fnv1a64(body.data(), body.size()));
  std::vector<std::byte>& bytes = out.bytes();
  bytes.insert(bytes.end(), body.begin(), body.end());
  return std::move(bytes);
}

std::uint64_t stateHash(const World& world) {
  detail::ByteWriter payload;
  detail::SnapshotCodec::encode(world, payload);
  return detail::fnv1a64(payload.bytes().data(), payload.bytes().size());
}

void saveSnapshot(const World& world, const std::filesystem::path& file) {
  const std::string source = describe(file);
  const std::vector<std::byte> bytes = saveSnapshot(world);
  requireReplaceable(file, source);
  int raw = -1;
  const std::filesystem::path temporary = createTemporaryBeside(file, raw, source);
  FileDescriptor fd(raw);
  try {
    writeAll(fd.get(), bytes, source);
    // On disk before the rename, so that a crash cannot leave an empty file in the old one's place.
    if (::fsync(fd.get()) != 0)
      throw Error(source + ": cannot be written (" + systemError(errno) + ")");
    if (!fd.close()) throw Error(source + ": cannot be written (" + systemError(errno) + ")");
    // again: the write took time, and something may have moved in
    requireReplaceable(file, source);
    if (::rename(temporary.c_str(), file.c_str()) != 0) {
      throw Error(source + ": cannot be written (" + systemError(errno) + ")");
    }
  } catch (...) {
    fd.close();
    ::unlink(temporary.c_str());
    throw;
  }
}

void restoreSnapshot(World& world, std::span<const std::byte> bytes) {
  restoreFrom(world, bytes, "snapshot");
}

void restoreSnapshot(World& world, const std::filesystem::path& file) {
  const std::string source = describe(file);
  const std::vector<std::byte> bytes = readSnapshotFile(file, source);
  restoreFrom(world, bytes, source);
}

}  // namespace tumble
