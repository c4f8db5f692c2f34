#include "isolated.h"

#include <csignal>
#include <cstring>
#include <exception>
#include <sys/wait.h>
#include <unistd.h>

namespace bench {

ChildOutcome runInChild(const std::function<std::string()>& work, unsigned timeLimitSeconds) {
  ChildOutcome outcome;
  int pipeEnds[2];
  if (pipe(pipeEnds) != 0) {
    outcome.failure = std::string("error: pipe: ") + std::strerror(errno);
    return outcome;
  }
  const pid_t child = fork();
  if (child < 0) {
    outcome.failure = std::string("error: fork: ") + std::strerror(errno);
    close(pipeEnds[0]);
    close(pipeEnds[1]);
    return outcome;
  }
  if (child == 0) {
    close(pipeEnds[0]);
    // The default action of SIGALRM ends the child: a hung engine becomes a failed row.
    alarm(timeLimitSeconds);
    int code = 0;
    std::string text;
    try {
      text = work();
    } catch (const std::exception& e) {
      text = std::string("error: ") + e.what();
      code = 3;
    }
    std::size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = write(pipeEnds[1], text.data() + written, text.size() - written);
      if (n <= 0) break;
      written += static_cast<std::size_t>(n);
    }
    close(pipeEnds[1]);
    // _exit: the parent's buffered streams and atexit handlers belong to the parent.
    _exit(code);
  }
  close(pipeEnds[1]);
  char buffer[4096];
  ssize_t n;
  while ((n = read(pipeEnds[0], buffer, sizeof buffer)) > 0)
    outcome.text.append(buffer, static_cast<std::size_t>(n));
  close(pipeEnds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    outcome.ok = true;
  } else if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    outcome.failure =
        signal == SIGALRM
            ? "timed out after " + std::to_string(timeLimitSeconds) + " s"
            : "crashed: signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  } else {
    outcome.failure = outcome.text.empty()
                          ? "error: exit code " + std::to_string(WEXITSTATUS(status))
                          : outcome.text;
  }
  return outcome;
}

}  // namespace bench
