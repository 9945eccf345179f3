#include "support/child_process.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace tino::bench {

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

namespace detail {

bool run_in_child(void* result, std::size_t size, const std::function<bool(void*)>& measure, long& peak_kib) {
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) return false;
  pid_t child = fork();
  if (child < 0) {
    close(pipe_ends[0]);
    close(pipe_ends[1]);
    return false;
  }
  if (child == 0) {
    close(pipe_ends[0]);
    // `result` is the child's own copy of the parent's memory: filled here, sent as bytes.
    bool sent = measure(result) && write(pipe_ends[1], result, size) == static_cast<ssize_t>(size);
    _exit(sent ? 0 : 1);  // no destructors, no atexit handlers of the parent's state
  }
  close(pipe_ends[1]);
  ssize_t got = read(pipe_ends[0], result, size);
  close(pipe_ends[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  peak_kib = usage.ru_maxrss;
  return got == static_cast<ssize_t>(size) && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace detail
}  // namespace tino::bench
