#pragma once
// The files `tumble run` writes (--csv, --png), checked before the run starts so that a long run
// never ends in an error it could have given at once, and never overwrites what it reads.

#include <filesystem>
#include <string>
#include <vector>

namespace tumble::demos {

struct OutputFile {
  std::string flag;  ///< the option that named it, e.g. "--csv"
  std::filesystem::path path;
};

/// Throws tumble::Error "FLAG = PATH: WHY" unless every output can be written without harm: it
/// is none of `inputs` and no other output (compared as files, so "./s.json", a symbolic link to
/// it or a hard link all count as s.json), its folder exists, it is a regular file or does not
/// exist yet, and it can be opened for writing. Leaves every file as it was.
void checkOutputFiles(const std::vector<std::filesystem::path>& inputs,
                      const std::vector<OutputFile>& outputs);

}  // namespace tumble::demos
