#include "xvfb_display.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace tumble::testing {
namespace {

constexpr int kStartTimeoutMs = 15000;

}  // namespace

XvfbDisplay::XvfbDisplay() {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("Xvfb: cannot make a pipe");
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("Xvfb: cannot fork");
  if (pid_ == 0) {
    close(fds[0]);
    const std::string fd = std::to_string(fds[1]);
    // Xvfb's own chatter (keymap warnings) would bury the test's output.
    freopen("/dev/null", "w", stderr);
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten",
           "tcp", "-noreset", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  // Xvfb writes the display number it chose, then a newline, once it accepts connections.
  std::string number;
  pollfd waitFor{fds[0], POLLIN, 0};
  while (poll(&waitFor, 1, kStartTimeoutMs) > 0) {
    char c = 0;
    if (read(fds[0], &c, 1) != 1 || c == '\n') break;
    number += c;
  }
  close(fds[0]);
  if (number.empty()) {
    int status = 0;
    kill(pid_, SIGTERM);
    waitpid(pid_, &status, 0);
    pid_ = -1;
    throw std::runtime_error(
        WIFEXITED(status) && WEXITSTATUS(status) == 127
            ? "Xvfb not found: install the xvfb package (.ci/install-deps does)"
            : "Xvfb did not start within 15 s");
  }
  name_ = ":" + number;
  setenv("DISPLAY", name_.c_str(), 1);
  unsetenv("WAYLAND_DISPLAY");
}

XvfbDisplay::~XvfbDisplay() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
}

}  // namespace tumble::testing
