// Snapshot files: restore reads only regular files (a symbolic link is followed to one), never
// more than the header declares, and names the file in every refusal; save replaces only a
// regular file, through a temporary of its own, and leaves everything else at the path alone.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include "support/bodies.h"
#include "support/expect_error.h"
#include "support/world_fingerprint.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::byte>;

std::unique_ptr<World> smallWorld() {
  auto world = std::make_unique<World>();
  BodyDef floor = testing::staticBox(Vec3(2.0, 0.5, 2.0), Vec3(0.0, -0.5, 0.0));
  floor.name = "floor";
  world->createBody(floor);
  BodyDef ball;
  ball.name = "ball";
  ball.shape = collision::Sphere{0.15};
  ball.position = Vec3(0.0, 0.5, 0.0);
  world->createBody(ball);
  for (int i = 0; i < 20; ++i) world->step(1.0 / 60.0);
  return world;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const fs::path& file, const Bytes& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

class ModuleSnapshotFile : public ::testing::Test {
protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("tumble_snapshot_file_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    saved = saveSnapshot(*source);
    before = saveSnapshot(target);
  }
  void TearDown() override { fs::remove_all(dir); }

  // Restoring `file` throws tumble::Error naming it and the reason; the target is unchanged.
  ::testing::AssertionResult restoreRefused(const fs::path& file,
                                            std::initializer_list<std::string> fragments) {
    std::vector<std::string> all{"snapshot '" + file.string() + "'"};
    all.insert(all.end(), fragments.begin(), fragments.end());
    try {
      restoreSnapshot(target, file);
      return ::testing::AssertionFailure() << "did not throw";
    } catch (const Error& e) {
      for (const std::string& f : all) {
        if (std::string(e.what()).find(f) == std::string::npos) {
          return ::testing::AssertionFailure()
                 << "\"" << e.what() << "\" does not mention \"" << f << "\"";
        }
      }
    } catch (const std::exception& e) {
      return ::testing::AssertionFailure() << "threw a non-tumble exception: " << e.what();
    }
    if (saveSnapshot(target) != before) return ::testing::AssertionFailure() << "the world changed";
    return ::testing::AssertionSuccess();
  }

  // The directory holds exactly these names: no temporary was left behind.
  ::testing::AssertionResult holdsOnly(std::vector<std::string> names) {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(dir))
      found.push_back(entry.path().filename().string());
    std::sort(found.begin(), found.end());
    std::sort(names.begin(), names.end());
    if (found != names) {
      auto r = ::testing::AssertionFailure() << "the folder holds:";
      for (const std::string& n : found) r << " " << n;
      return r;
    }
    return ::testing::AssertionSuccess();
  }

  fs::path dir;
  std::unique_ptr<World> source = smallWorld();
  World target;
  Bytes saved, before;
};

// ---- reading ---------------------------------------------------------------------------------

TEST_F(ModuleSnapshotFile, ADirectoryIsRefusedByName) {
  EXPECT_TRUE(restoreRefused(dir, {"it is a directory, not a regular file"}));
}

// Opening a FIFO for reading waits for a writer; a watchdog plays that writer if the restore is
// still waiting after ten seconds, so that a regression fails here instead of hanging the run.
TEST_F(ModuleSnapshotFile, AFifoIsRefusedWithoutWaitingForAWriter) {
  const fs::path fifo = dir / "pipe.snap";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::atomic<bool> hadToUnblock{false};
  std::thread watchdog([&] {
    std::unique_lock<std::mutex> lock(mutex);
    if (finished.wait_for(lock, std::chrono::seconds(10), [&] { return done; })) return;
    hadToUnblock = true;
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
  });
  const auto result = restoreRefused(fifo, {"it is a FIFO, not a regular file"});
  {
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
  }
  finished.notify_one();
  watchdog.join();
  EXPECT_FALSE(hadToUnblock) << "the restore waited on the FIFO";
  EXPECT_TRUE(result);
}

TEST_F(ModuleSnapshotFile, DevicesAreRefusedWithoutBeingRead) {
  EXPECT_TRUE(restoreRefused("/dev/zero", {"it is a character device, not a regular file"}));
  EXPECT_TRUE(restoreRefused("/dev/urandom", {"it is a character device, not a regular file"}));
}

TEST_F(ModuleSnapshotFile, ASymbolicLinkToASnapshotIsFollowed) {
  const fs::path real = dir / "real.snap", link = dir / "link.snap";
  writeFile(real, saved);
  fs::create_symlink(real, link);
  restoreSnapshot(target, link);
  EXPECT_EQ(saveSnapshot(target), saved);
  const fs::path dangling = dir / "dangling.snap";
  fs::create_symlink(dir / "nowhere.snap", dangling);
  target.step(1.0 / 60.0);
  before = saveSnapshot(target);
  EXPECT_TRUE(restoreRefused(dangling, {"cannot be opened for reading"}));
  const fs::path toDevice = dir / "zero.snap";
  fs::create_symlink("/dev/zero", toDevice);
  EXPECT_TRUE(restoreRefused(toDevice, {"it is a character device, not a regular file"}));
}

TEST_F(ModuleSnapshotFile, AFileShorterOrLongerThanItsHeaderSaysIsRefused) {
  const fs::path file = dir / "x.snap";
  Bytes shorter(saved.begin(), saved.end() - 10);
  writeFile(file, shorter);
  EXPECT_TRUE(restoreRefused(file, {"truncated at byte " + std::to_string(shorter.size()),
                                    "the header promises"}));
  Bytes headerOnly(saved.begin(), saved.begin() + 20);
  writeFile(file, headerOnly);
  EXPECT_TRUE(restoreRefused(file, {"truncated at byte 20"}));
  Bytes longer = saved;
  longer.insert(longer.end(), 10, std::byte{7});
  writeFile(file, longer);
  EXPECT_TRUE(restoreRefused(file, {"header: 10 unexpected bytes after the payload's " +
                                    std::to_string(saved.size() - 28)}));
}

// A header that promises more than kMaxSnapshotBytes is refused before anything is allocated,
// and a file far longer than its header says is read no further than that: a sparse file of
// 8 GiB costs no memory and little time.
TEST_F(ModuleSnapshotFile, TheReadIsBoundedByTheHeaderAndTheMaximum) {
  const fs::path file = dir / "x.snap";
  Bytes huge = saved;
  const std::uint64_t promise = kMaxSnapshotBytes;  // header plus this exceeds the maximum
  for (int i = 0; i < 8; ++i) huge[12 + i] = static_cast<std::byte>(promise >> (8 * i));
  writeFile(file, huge);
  EXPECT_TRUE(restoreRefused(file, {"payload length = " + std::to_string(promise), "at most"}));

  writeFile(file, saved);
  const off_t sparse = off_t{8} << 30;
  ASSERT_EQ(::truncate(file.c_str(), sparse), 0);
  EXPECT_TRUE(restoreRefused(file, {std::to_string(sparse - static_cast<off_t>(saved.size())) +
                                    " unexpected bytes"}));
  // The same bytes in memory are refused the same way.
  EXPECT_TRUE(
      throwsErrorMentioning([&] { restoreSnapshot(target, huge); }, {"payload length", "at most"}));
}

// ---- writing ---------------------------------------------------------------------------------

TEST_F(ModuleSnapshotFile, SaveReplacesARegularFileAndLeavesNoTemporary) {
  const fs::path file = dir / "x.snap";
  writeFile(file, Bytes(5, std::byte{1}));
  saveSnapshot(*source, file);
  restoreSnapshot(target, file);
  EXPECT_EQ(saveSnapshot(target), saved);
  EXPECT_TRUE(holdsOnly({"x.snap"}));
}

TEST_F(ModuleSnapshotFile, AStrayPartialFileIsNeverTouched) {
  const fs::path file = dir / "x.snap", stray = dir / "x.snap.partial";
  std::ofstream(stray) << "someone else's";
  saveSnapshot(*source, file);
  EXPECT_EQ(contents(stray), "someone else's");
  restoreSnapshot(target, file);
  EXPECT_EQ(saveSnapshot(target), saved);
  EXPECT_TRUE(holdsOnly({"x.snap", "x.snap.partial"}));
}

TEST_F(ModuleSnapshotFile, SaveRefusesToReplaceADirectory) {
  const fs::path file = dir / "x.snap";
  fs::create_directory(file);
  EXPECT_TRUE(throwsErrorMentioning([&] { saveSnapshot(*source, file); },
                                    {"snapshot '" + file.string() + "'",
                                     "it is a directory, not a regular file"}));
  EXPECT_TRUE(fs::is_directory(file));
  EXPECT_TRUE(holdsOnly({"x.snap"}));
}

TEST_F(ModuleSnapshotFile, SaveRefusesToReplaceAFifo) {
  const fs::path file = dir / "x.snap";
  ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0);
  EXPECT_TRUE(
      throwsErrorMentioning([&] { saveSnapshot(*source, file); }, {file.string(), "it is a FIFO"}));
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(file)));
  EXPECT_TRUE(holdsOnly({"x.snap"}));
}

// A device node of our own (root can make one); elsewhere /dev/null, which the check refuses
// before anything is created beside it.
TEST_F(ModuleSnapshotFile, SaveRefusesToReplaceADevice) {
  fs::path device = dir / "null.snap";
  if (::mknod(device.c_str(), S_IFCHR | 0600, makedev(1, 3)) != 0) device = "/dev/null";
  EXPECT_TRUE(
      throwsErrorMentioning([&] { saveSnapshot(*source, device); },
                            {device.string(), "it is a character device, not a regular file"}));
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(device)));
  if (device != "/dev/null") {
    EXPECT_TRUE(holdsOnly({"null.snap"}));
  }
}

TEST_F(ModuleSnapshotFile, SaveRefusesToReplaceASymbolicLink) {
  const fs::path real = dir / "real.snap", link = dir / "x.snap";
  std::ofstream(real) << "kept";
  fs::create_symlink(real, link);
  EXPECT_TRUE(throwsErrorMentioning([&] { saveSnapshot(*source, link); },
                                    {link.string(), "it is a symbolic link"}));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(contents(real), "kept");
  EXPECT_TRUE(holdsOnly({"real.snap", "x.snap"}));
}

// A write that fails half-way (here the file size limit, which makes write() fail with EFBIG)
// removes its temporary and leaves the older snapshot as it was.
TEST_F(ModuleSnapshotFile, AFailedWriteRemovesTheTemporaryAndKeepsTheOldFile) {
  const fs::path file = dir / "x.snap";
  writeFile(file, saved);
  target.step(1.0 / 60.0);
  ASSERT_GT(saveSnapshot(target).size(), 64u);
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const auto result = throwsErrorMentioning([&] { saveSnapshot(target, file); },
                                            {file.string(), "cannot be written"});
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(result);
  EXPECT_TRUE(holdsOnly({"x.snap"}));
  restoreSnapshot(target, file);
  EXPECT_EQ(saveSnapshot(target), saved);
}

}  // namespace
}  // namespace tumble::testing
