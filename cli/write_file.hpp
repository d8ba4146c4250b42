// cli/write_file.hpp — how the commands write their outputs: to a temporary name, then renamed,
// so that a failed or interrupted run never leaves a half-written report.
#pragma once

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace orientcheck::cli {

/// Write `content` to `path` atomically; on failure print why (prefixed by `who`) and return false.
inline bool write_atomically(const std::string& path, const std::string& content, const std::string& who) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      std::cerr << who << ": cannot write " << tmp << "\n";
      return false;
    }
    out << content;
    out.flush();
    if (!out) {
      std::cerr << who << ": write failed for " << tmp << " (disk full?)\n";
      out.close();
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::cerr << who << ": cannot rename " << tmp << " to " << path << ": " << ec.message() << "\n";
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace orientcheck::cli
