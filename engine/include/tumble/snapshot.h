#pragma once
// Snapshots: a world's whole state in a binary file or buffer. A world restored from one continues
// bit for bit as the saved world would have: bodies (with their ids), settings, time, the
// persistent contact manifolds with their accumulated impulses, and the solver's sweep order.
//
// Format (docs/api.md, "Snapshots"): the 8-byte magic "TUMBSNAP", a little-endian u32 version, a
// u64 payload length, the u64 FNV-1a hash of the payload, then the payload; doubles are stored as
// their exact bit patterns, little-endian.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "tumble/world.h"

namespace tumble {

/// The format version this library writes and the only one it reads.
inline constexpr std::uint32_t kSnapshotVersion = 3;

/// The largest snapshot, header included, that is written or read (1 GiB): a header promising
/// more is refused before anything is allocated for it.
inline constexpr std::uint64_t kMaxSnapshotBytes = std::uint64_t{1} << 30;

/// The world's whole state as bytes. Throws tumble::Error if they would exceed kMaxSnapshotBytes.
std::vector<std::byte> saveSnapshot(const World& world);

/// A 64-bit hash (FNV-1a) of everything a snapshot holds: two worlds with the same hash are, but
/// for a one in 2^64 chance, in the same state bit for bit, and will step alike. It is the
/// checksum in the header saveSnapshot writes, without the bytes.
std::uint64_t stateHash(const World& world);
/// Writes the world's state to `file` through a new temporary file beside it (`FILE.partial-`
/// and 16 hex digits, created exclusively, so no other file is ever overwritten), synced and then
/// renamed over `file`: a failed save leaves any older snapshot intact and removes the temporary.
/// `file` must be absent or a regular file; a directory, device, FIFO, socket or symbolic link
/// there is left alone. Throws tumble::Error naming the file if it cannot be written.
void saveSnapshot(const World& world, const std::filesystem::path& file);

/// Replaces everything in `world` with the state in `bytes`. The bytes are checked in full first:
/// bad magic, another version, truncation (with the byte offset), a checksum mismatch, a field
/// out of range (e.g. "body 3: mass_properties.mass = -1: ...") or a state the world could not
/// have reached (an index, owner, generation or count that disagrees with the rest) throws
/// tumble::Error and leaves `world` unchanged. Every snapshot a world saved restores.
void restoreSnapshot(World& world, std::span<const std::byte> bytes);

/// As above, reading `file`; the message names the file. Only a regular file is read (a symbolic
/// link is followed to one); a directory, device, FIFO or socket is refused without being read,
/// and no more than the header's declared length (at most kMaxSnapshotBytes) is read.
void restoreSnapshot(World& world, const std::filesystem::path& file);

}  // namespace tumble
