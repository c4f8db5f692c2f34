#pragma once
// The CSV trace of a run: one row per body per recorded step, every number to full precision.
// The columns are a stable interface (docs/scenes.md): step,time,body,x,y,z,qw,qx,qy,qz,vx,vy,
// vz,wx,wy,wz.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "tumble/world.h"

namespace tumble::demos {

class CsvRecorder {
public:
  /// Opens `file` and writes the header; throws tumble::Error if it cannot be opened or written.
  explicit CsvRecorder(const std::string& file);

  /// One row for every body in `world`, in creation order, flushed to the file at once: a write
  /// that fails (a full disk, a file size limit) throws tumble::Error naming the file and `step`,
  /// and the rows of every earlier step are in the file whole.
  void record(const World& world, std::int64_t step);

  /// Flushes and closes; throws tumble::Error if anything failed to reach the file.
  void close();

private:
  /// Throws tumble::Error saying that writing `what` failed, if any write so far did.
  void flush(const std::string& what);

  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::string path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
};

/// A body name as a CSV field: quoted (RFC 4180) when it holds a comma, quote or line break.
std::string csvField(const std::string& text);

}  // namespace tumble::demos
