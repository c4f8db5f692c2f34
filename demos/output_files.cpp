#include "output_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tumble/error.h"

namespace tumble::demos {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const OutputFile& output, const std::string& why) {
  throw Error(output.flag + " = " + output.path.string() + ": " + why);
}

bool pathExists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

// Whether `a` and `b` name one file. Files that exist are compared by device and inode, which
// sees through "./", "..", symbolic and hard links; paths not yet created by where they would be.
bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (pathExists(a) && pathExists(b)) return fs::equivalent(a, b, ec);
  if (pathExists(a) || pathExists(b)) return false;
  const fs::path left = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path right = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return !ec && left == right;
}

// Opens the file for writing without truncating it, or creates it and removes it again: what
// the run will do later, minus any change to the file.
void checkWritable(const OutputFile& output, bool existed) {
  const char* name = output.path.c_str();
  const int flags = O_WRONLY | O_NOCTTY | O_CLOEXEC | (existed ? 0 : O_CREAT | O_EXCL);
  const int fd = ::open(name, flags, 0666);
  if (fd < 0) {
    refuse(output, std::string(existed ? "cannot be opened for writing: " : "cannot be created: ") +
                       std::strerror(errno));
  }
  ::close(fd);
  if (!existed) ::unlink(name);
}

void checkOne(const OutputFile& output) {
  if (output.path.empty()) refuse(output, "an empty path; give a file name");
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(output.path, ec)) && !pathExists(output.path)) {
    refuse(output, "a symbolic link to a file that does not exist; give the file itself");
  }
  const fs::file_status status = fs::status(output.path, ec);
  if (status.type() == fs::file_type::not_found) {
    const fs::path folder = output.path.has_parent_path() ? output.path.parent_path() : ".";
    const fs::file_status folderStatus = fs::status(folder, ec);
    if (folderStatus.type() == fs::file_type::not_found) {
      refuse(output, "the folder " + folder.string() + " does not exist");
    }
    if (!fs::is_directory(folderStatus)) refuse(output, folder.string() + " is not a folder");
    checkWritable(output, false);
    return;
  }
  if (ec) refuse(output, "cannot be checked: " + ec.message());
  if (fs::is_directory(status)) refuse(output, "is a folder; give a file name");
  if (!fs::is_regular_file(status)) {
    refuse(output, "not a regular file (a device, pipe or socket); give a path to a file");
  }
  checkWritable(output, true);
}

}  // namespace

void checkOutputFiles(const std::vector<fs::path>& inputs, const std::vector<OutputFile>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (const fs::path& input : inputs) {
      if (sameFile(outputs[i].path, input)) {
        refuse(outputs[i], "is the scene file " + input.string() + ", which writing would destroy");
      }
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (sameFile(outputs[i].path, outputs[k].path)) {
        refuse(outputs[i], "the same file as " + outputs[k].flag + " = " +
                               outputs[k].path.string() + "; give each output its own file");
      }
    }
  }
  for (const OutputFile& output : outputs) checkOne(output);
}

}  // namespace tumble::demos
