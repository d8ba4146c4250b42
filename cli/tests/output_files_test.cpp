// Tests of cli/output_files.hpp (label reliability): only regular files are replaced, devices
// and FIFOs are written through, all outputs of a command are committed together, and
// concurrent writers of one path leave one complete file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "output_files.hpp"

namespace {

namespace fs = std::filesystem;
using orientcheck::cli::OutputSet;
using orientcheck::cli::write_atomically;

class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("output-files-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir / "readonly.json", fs::perms::owner_all, ec);
    fs::remove_all(dir, ec);
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  /// Files in dir whose name starts with '.': temporaries left behind.
  int temporaries() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().front() == '.') ++n;
    return n;
  }
  fs::path dir;
};

TEST_F(OutputFiles, ReplacesARegularFileAndLeavesNoTemporary) {
  const fs::path f = dir / "out.json";
  std::ofstream(f) << "old";
  ASSERT_TRUE(write_atomically(f.string(), "new", "test"));
  EXPECT_EQ(read(f), "new");
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFiles, SymlinkIsFollowedNotReplaced) {
  const fs::path target = dir / "real.json", link = dir / "link.json";
  std::ofstream(target) << "old";
  fs::create_symlink(target, link);
  ASSERT_TRUE(write_atomically(link.string(), "new", "test"));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read(target), "new");
}

TEST_F(OutputFiles, ReadOnlyFileIsNotReplacedEvenByRoot) {
  const fs::path f = dir / "readonly.json";
  std::ofstream(f) << "old";
  fs::permissions(f, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  EXPECT_FALSE(write_atomically(f.string(), "new", "test"));
  EXPECT_EQ(read(f), "old");
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFiles, DirectoryIsRefused) {
  fs::create_directories(dir / "sub");
  EXPECT_FALSE(write_atomically((dir / "sub").string(), "new", "test"));
  EXPECT_TRUE(fs::is_directory(dir / "sub"));
}

// The class of /dev/null, /dev/full and a pipe: written through, never replaced by a regular file.
TEST_F(OutputFiles, FifoIsWrittenThroughNotReplaced) {
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = read(fifo); });
  const bool ok = write_atomically(fifo.string(), "through the pipe", "test");
  reader.join();
  EXPECT_TRUE(ok);
  EXPECT_EQ(got, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fifo));
}

// The devices themselves, as the issue named them: /dev/null is written through and stays a
// character device (before, as root, --json /dev/null replaced it with a regular file); /dev/full
// is written through too, and its ENOSPC is a failed write that replaces nothing.
TEST_F(OutputFiles, DevNullIsWrittenThroughAndStaysADevice) {
  EXPECT_TRUE(write_atomically("/dev/null", "discarded", "test"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(OutputFiles, DevFullFailsAndReplacesNothing) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const fs::path other = dir / "other.json";
  std::ofstream(other) << "old";
  OutputSet out("test");
  out.add(other.string(), "new");
  out.add("/dev/full", "a write that cannot succeed");
  EXPECT_FALSE(out.commit());
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_EQ(read(other), "old");
  EXPECT_EQ(temporaries(), 0);
}

// A staged directory (conformance's repro/) is swapped in with the files, and only if they all
// could be written: before, the repro directory was replaced before the Markdown failed.
TEST_F(OutputFiles, StagedDirectoryIsSwappedInWithTheFiles) {
  fs::create_directories(dir / "repro");
  std::ofstream(dir / "repro" / "old.cpp") << "old";
  fs::create_directories(dir / ".repro.staging");
  std::ofstream(dir / ".repro.staging" / "new.cpp") << "new";
  OutputSet out("test");
  out.add((dir / "report.json").string(), "{}");
  out.add_directory((dir / "repro").string(), (dir / ".repro.staging").string());
  EXPECT_TRUE(out.commit());
  EXPECT_TRUE(fs::exists(dir / "repro" / "new.cpp"));
  EXPECT_FALSE(fs::exists(dir / "repro" / "old.cpp"));
  EXPECT_FALSE(fs::exists(dir / ".repro.staging"));
  EXPECT_EQ(read(dir / "report.json"), "{}");
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFiles, StagedDirectoryIsNotSwappedInWhenAFileFails) {
  fs::create_directories(dir / "repro");
  std::ofstream(dir / "repro" / "old.cpp") << "old";
  fs::create_directories(dir / ".repro.staging");
  std::ofstream(dir / ".repro.staging" / "new.cpp") << "new";
  fs::create_directories(dir / "report.md");  // a directory: the Markdown cannot be written
  OutputSet out("test");
  out.add((dir / "report.md").string(), "# report");
  out.add_directory((dir / "repro").string(), (dir / ".repro.staging").string());
  EXPECT_FALSE(out.commit());
  EXPECT_TRUE(fs::exists(dir / "repro" / "old.cpp"));
  EXPECT_FALSE(fs::exists(dir / "repro" / "new.cpp"));
  EXPECT_FALSE(fs::exists(dir / ".repro.staging"));  // the staging directory is removed
}

TEST_F(OutputFiles, AFailingOutputReplacesNoneOfTheOthers) {
  const fs::path first = dir / "first.json";
  std::ofstream(first) << "old";
  OutputSet out("test");
  out.add(first.string(), "new");
  out.add("/proc/no-such-dir/second.csv", "never");  // cannot be created
  EXPECT_FALSE(out.commit());
  EXPECT_EQ(read(first), "old");
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFiles, RefusedTargetWritesNothingAtAll) {
  const fs::path first = dir / "first.json";
  fs::create_directories(dir / "adir");
  OutputSet out("test");
  out.add(first.string(), "new");
  out.add((dir / "adir").string(), "never");
  EXPECT_FALSE(out.commit());
  EXPECT_FALSE(fs::exists(first));
}

// Two runs writing the same output: each rename is atomic and each temporary has its own name,
// so the file is always one complete version (before: a fixed "<path>.tmp" mixed them).
TEST_F(OutputFiles, ConcurrentWritersLeaveOneCompleteVersion) {
  const fs::path f = dir / "shared.json";
  const std::string a(200000, 'a'), b(300000, 'b');
  std::thread ta([&] {
    for (int i = 0; i < 30; ++i) EXPECT_TRUE(write_atomically(f.string(), a, "a"));
  });
  std::thread tb([&] {
    for (int i = 0; i < 30; ++i) EXPECT_TRUE(write_atomically(f.string(), b, "b"));
  });
  ta.join();
  tb.join();
  const std::string got = read(f);
  EXPECT_TRUE(got == a || got == b) << "mixed file of " << got.size() << " bytes";
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputFiles, KeepsTheModeOfTheFileItReplaces) {
  const fs::path f = dir / "mode.json";
  std::ofstream(f) << "old";
  fs::permissions(f, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  ASSERT_TRUE(write_atomically(f.string(), "new", "test"));
  EXPECT_EQ(fs::status(f).permissions(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

}  // namespace
