// cli/output_files.hpp — how every command writes its outputs: all of them, or none.
//
// An OutputSet stages the files one command writes and commits them together, only after every
// one of them was written in full:
//  - each file is written to a unique temporary name in its target's directory
//    (".<name>.XXXXXX", mkstemp), then renamed over the target, so an interrupted or failed run
//    leaves the previous file, and two runs writing the same path leave one complete version;
//  - nothing is renamed until every temporary is complete: a command that fails on its second
//    output has replaced none of them;
//  - only a regular file (or a path that does not exist) is ever replaced. A symlink is followed
//    (its target is replaced, the link stays); a character device or a FIFO the user named
//    (/dev/null, /dev/stdout, a pipe) is written through, never replaced; a directory, a socket, a
//    block device or a read-only file (no owner write bit: root would otherwise replace it) is an
//    error, and nothing is written.
//  - a directory of outputs (conformance's repro/) is written in full into a staging directory
//    beside it and swapped in by the same commit, after the files are ready: a run that fails
//    on a file leaves the previous directory as it was.
// docs/using-orientcheck.md ("Outputs on failure and interruption") says what each command does.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace orientcheck::cli {

class OutputSet {
 public:
  /// `who` prefixes every error message ("orientcheck accuracy").
  explicit OutputSet(std::string who) : who_(std::move(who)) {}
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  /// A staging directory never committed is removed.
  ~OutputSet() {
    std::error_code ec;
    for (const StagedDir& d : dirs_) std::filesystem::remove_all(d.staging, ec);
  }

  /// Stage `content` for `path` (written only by commit()).
  void add(std::string path, std::string content) { staged_.push_back({std::move(path), std::move(content)}); }

  /// Stage a directory: `staging` (complete, in the same directory as `target`) replaces
  /// `target` on commit, after every file is ready; until then `target` is untouched. The
  /// OutputSet owns `staging` from here on (removed on failure, or if never committed).
  void add_directory(std::string target, std::string staging) { dirs_.push_back({std::move(target), std::move(staging)}); }

  /// Write every staged file, then replace the targets; on failure print why and return false,
  /// having replaced nothing (unless a rename itself fails midway, which is reported by name).
  bool commit();

 private:
  struct Staged {
    std::string path, content;
  };
  struct StagedDir {
    std::string target, staging;
  };
  std::string who_;
  std::vector<Staged> staged_;
  std::vector<StagedDir> dirs_;
};

namespace output_detail {

inline bool write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

/// Where a staged file goes, decided before anything is written.
struct Plan {
  std::string path;     // as given
  std::string target;   // the file replaced (a symlink resolved) or written through
  bool through = false; // a character device or FIFO: written to, never replaced
  std::string tmp;      // the temporary, once written
};

}  // namespace output_detail

inline bool OutputSet::commit() {
  namespace fs = std::filesystem;
  using output_detail::Plan;
  std::vector<Plan> plans;
  const auto fail = [&](const std::string& why) {
    std::cerr << who_ << ": " << why << "\n";
    std::error_code ec;
    for (const Plan& p : plans)
      if (!p.tmp.empty()) fs::remove(p.tmp, ec);
    for (const StagedDir& d : dirs_) fs::remove_all(d.staging, ec);
    dirs_.clear();
    return false;
  };
  // 1. Decide every target; refuse what must not be replaced, before writing anything.
  for (const Staged& s : staged_) {
    Plan p;
    p.path = s.path;
    p.target = s.path;
    struct stat st {};
    if (::stat(s.path.c_str(), &st) == 0) {
      if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
        p.through = true;
      } else if (S_ISREG(st.st_mode)) {
        std::error_code ec;
        p.target = fs::canonical(s.path, ec).string();  // a symlink's target is replaced, not the link
        if (ec) return fail("cannot resolve " + s.path + ": " + ec.message());
        if ((st.st_mode & S_IWUSR) == 0)
          return fail(s.path + " is read-only (no owner write permission): not replaced; nothing was written");
      } else {
        const char* what = S_ISDIR(st.st_mode) ? "a directory" : S_ISBLK(st.st_mode) ? "a block device" : "not a regular file";
        return fail(s.path + " is " + std::string(what) + ": refusing to write there; nothing was written");
      }
    } else if (errno != ENOENT) {
      return fail("cannot use " + s.path + ": " + std::strerror(errno) + "; nothing was written");
    } else {
      struct stat lst {};
      if (::lstat(s.path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
        return fail(s.path + " is a dangling symlink: refusing to write there; nothing was written");
    }
    plans.push_back(std::move(p));
  }
  for (const StagedDir& d : dirs_) {
    struct stat st {};
    if (::stat(d.target.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
      return fail(d.target + " exists and is not a directory: refusing to replace it; nothing was written");
  }
  // 2. Write every regular output to a unique temporary beside its target.
  for (std::size_t i = 0; i < plans.size(); ++i) {
    Plan& p = plans[i];
    if (p.through) continue;
    const fs::path target(p.target);
    std::error_code ec;
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    fs::create_directories(dir, ec);
    std::string tmpl = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) return fail("cannot write in " + dir.string() + ": " + std::strerror(errno) + "; nothing was replaced");
    p.tmp = tmpl;
    struct stat st {};
    const mode_t mode = ::stat(p.target.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0644;  // keep an existing file's mode
    ::fchmod(fd, mode);
    const bool ok = output_detail::write_all(fd, staged_[i].content);
    const int saved = errno;
    if (::close(fd) != 0 || !ok)
      return fail("write failed for " + p.path + ": " + std::strerror(ok ? errno : saved) + "; nothing was replaced");
  }
  // 3. Devices and FIFOs the user named: written through, now that everything else is ready.
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (!plans[i].through) continue;
    const int fd = ::open(plans[i].target.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return fail("cannot open " + plans[i].path + ": " + std::strerror(errno) + "; nothing was replaced");
    const bool ok = output_detail::write_all(fd, staged_[i].content);
    const int saved = errno;
    ::close(fd);
    if (!ok) return fail("write failed for " + plans[i].path + ": " + std::strerror(saved) + "; nothing was replaced");
  }
  // 4. Replace the targets.
  for (std::size_t i = 0; i < plans.size(); ++i) {
    Plan& p = plans[i];
    if (p.through) continue;
    if (::rename(p.tmp.c_str(), p.target.c_str()) != 0) {
      std::string done;
      for (std::size_t k = 0; k < i; ++k)
        if (!plans[k].through) done += (done.empty() ? "" : ", ") + plans[k].path;
      return fail("cannot replace " + p.path + ": " + std::strerror(errno) +
                  (done.empty() ? std::string("; nothing was replaced") : "; already replaced: " + done));
    }
    p.tmp.clear();
  }
  // 5. Swap in the staged directories: the old one is moved aside, the new one renamed in, the
  //    old one removed.
  for (std::size_t i = 0; i < dirs_.size(); ++i) {
    const StagedDir& d = dirs_[i];
    std::error_code ec;
    const fs::path target(d.target);
    const fs::path aside = (target.has_parent_path() ? target.parent_path() : fs::path(".")) /
                           ("." + target.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::remove_all(aside, ec);
    const bool had = fs::exists(target, ec);
    if (had && ::rename(d.target.c_str(), aside.c_str()) != 0)
      return fail("cannot move " + d.target + " aside: " + std::strerror(errno) + "; the files were replaced, the directory not");
    if (::rename(d.staging.c_str(), d.target.c_str()) != 0) {
      const int saved = errno;
      if (had) ::rename(aside.c_str(), d.target.c_str());
      return fail("cannot move " + d.staging + " to " + d.target + ": " + std::strerror(saved) +
                  "; the files were replaced, the directory not");
    }
    fs::remove_all(aside, ec);
  }
  dirs_.clear();
  return true;
}

/// One file alone, with the same discipline.
inline bool write_atomically(const std::string& path, const std::string& content, const std::string& who) {
  OutputSet out(who);
  out.add(path, content);
  return out.commit();
}

}  // namespace orientcheck::cli
