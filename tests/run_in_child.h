// Runs a piece of a test in a forked child, for tests of what must abort (a BIOFID_CHECK on a
// broken invariant): the child's end and its stderr come back to the test.
//
//   const ChildOutcome out = RunInChild([] { BIOFID_CHECK(false) << "why"; });
//   CHECK(out.signal == SIGABRT);
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include <catch2/catch.hpp>

namespace biofid::testing {

struct ChildOutcome {
  int signal = 0;  // the signal that ended the child, 0 if it exited
  std::string stderr_text;
};

template <class F>
ChildOutcome RunInChild(F body) {
  int pipe_fds[2];
  REQUIRE(pipe(pipe_fds) == 0);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    close(pipe_fds[0]);
    dup2(pipe_fds[1], STDERR_FILENO);
    body();
    _exit(0);
  }
  close(pipe_fds[1]);
  ChildOutcome out;
  char buffer[512];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    out.stderr_text.append(buffer, static_cast<size_t>(n));
  close(pipe_fds[0]);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  return out;
}

}  // namespace biofid::testing
