#include "csv_recorder.h"

#include <cerrno>
#include <cstring>

#include "tumble/error.h"

namespace tumble::demos {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

CsvRecorder::CsvRecorder(const std::string& file)
    : path_(file), file_(std::fopen(file.c_str(), "w")) {
  if (!file_) {
    throw Error("--csv = " + file + ": cannot be opened for writing: " + std::strerror(errno));
  }
  errno = 0;
  std::fputs("step,time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n", file_.get());
  flush("the header");
}

void CsvRecorder::record(const World& world, std::int64_t step) {
  errno = 0;  // so that flush() reports the error of these writes and no older one
  const std::vector<BodyId> ids = world.bodyIds();
  for (const BodyId id : ids) {
    const Body& b = world.body(id);
    const Vec3& x = b.position();
    const Quat& q = b.orientation();
    const Vec3& v = b.linearVelocity();
    const Vec3& w = b.angularVelocity();
    // Unnamed bodies get their creation index, so that every row still says which body it is.
    const std::string name = b.name().empty() ? "#" + std::to_string(id.index) : csvField(b.name());
    std::fprintf(file_.get(),
                 "%lld,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                 "%.17g,%.17g\n",
                 static_cast<long long>(step), world.time(), name.c_str(), x.x(), x.y(), x.z(),
                 q.w(), q.x(), q.y(), q.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
  }
  flush("the rows of step " + std::to_string(step));
}

void CsvRecorder::flush(const std::string& what) {
  if (std::fflush(file_.get()) == 0 && std::ferror(file_.get()) == 0) return;
  const int error = errno;
  throw Error("--csv = " + path_ + ": writing " + what + " failed" +
              (error ? std::string(": ") + std::strerror(error) : std::string()));
}

void CsvRecorder::close() {
  std::FILE* f = file_.release();
  errno = 0;
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) {
    const int error = errno;
    throw Error("--csv = " + path_ + ": closing the file failed" +
                (error ? std::string(": ") + std::strerror(error) : std::string()));
  }
}

}  // namespace tumble::demos
