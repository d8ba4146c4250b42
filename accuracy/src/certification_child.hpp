// accuracy/src/certification_child.hpp — the certification child (internal): evaluating an MPFI
// certificate in a child process, because Boost 1.74 can terminate the process on an
// ambiguous interval comparison.
#pragma once

#include <optional>

#include "study_support.hpp"

namespace orientcheck::accuracy::study_detail {

/// Runs f() -> {lower, upper, width} in a child process and returns its result, or nothing if
/// the child failed. Why a child: Boost 1.74 throws from a noexcept function when an interval
/// comparison is ambiguous (mpfi.hpp:284-293, mpfi_float_imp::compare), which terminates the
/// process; a method's formula evaluated in MPFI can branch on such a comparison. Called only
/// when no other thread runs (after the grid's pool has joined).
template <class F>
std::optional<Bounds> in_child_process(F f) {
  int fd[2];
  if (pipe(fd) != 0) return std::nullopt;
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    close(fd[0]);
    const int devnull = open("/dev/null", O_WRONLY);  // the abort message is expected noise
    if (devnull >= 0) dup2(devnull, 2);
    const Bounds b = f();
    const bool ok = write(fd[1], &b, sizeof b) == static_cast<ssize_t>(sizeof b);
    _exit(ok ? 0 : 1);
  }
  close(fd[1]);
  Bounds b;
  std::size_t got = 0;
  while (got < sizeof b) {
    const ssize_t n = read(fd[0], reinterpret_cast<char*>(&b) + got, sizeof b - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got != sizeof b || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return b;
}

}  // namespace orientcheck::accuracy::study_detail
