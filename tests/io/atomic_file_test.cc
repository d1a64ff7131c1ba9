#include "lib/io/atomic_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <functional>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "tests/support/test_data.h"

namespace orc::io {
namespace {

namespace fs = std::filesystem;

// Every entry of a folder, temporary files included.
std::vector<std::string> Entries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputTransaction, NothingAppearsBeforeCommitThenEverything) {
  const std::string dir = orc::testing::TempDir("tx_all");
  OutputTransaction out;
  out.Add(dir + "/cert.pb", "binary");
  out.Add(dir + "/cert.html", "<html>");
  EXPECT_FALSE(fs::exists(dir + "/cert.pb"));
  EXPECT_FALSE(fs::exists(dir + "/cert.html"));
  EXPECT_EQ(internal::RegisteredTemporaries(), 2);
  out.Commit();
  EXPECT_EQ(ReadFileBytes(dir + "/cert.pb"), "binary");
  EXPECT_EQ(ReadFileBytes(dir + "/cert.html"), "<html>");
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"cert.html", "cert.pb"}));
  EXPECT_EQ(internal::RegisteredTemporaries(), 0);
}

// The certify case: the .pb is written, the HTML's folder is missing. Nothing
// may be left, and an earlier certificate stays as it was.
TEST(OutputTransaction, ALaterFailureLeavesNoOutputAndKeepsTheOldOne) {
  const std::string dir = orc::testing::TempDir("tx_fail");
  WriteFileAtomic(dir + "/cert.pb", "old");
  const std::string message = Message([&] {
    OutputTransaction out;
    out.Add(dir + "/cert.pb", "new");
    out.Add(dir + "/no-such-folder/cert.html", "<html>");
    out.Commit();
  });
  EXPECT_NE(message.find("no-such-folder/cert.html: cannot write: the folder"), std::string::npos)
      << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_EQ(ReadFileBytes(dir + "/cert.pb"), "old");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"cert.pb"});
  EXPECT_EQ(internal::RegisteredTemporaries(), 0);
}

TEST(OutputTransaction, AFolderInTheWayIsRefusedBeforeAnythingIsWritten) {
  const std::string dir = orc::testing::TempDir("tx_dir");
  fs::create_directory(dir + "/cert.txt");
  const std::string message = Message([&] {
    OutputTransaction out;
    out.Add(dir + "/cert.pb", "new");
    out.Add(dir + "/cert.txt", "text");
    out.Commit();
  });
  EXPECT_NE(message.find("cert.txt: is a folder"), std::string::npos) << message;
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"cert.txt"});
}

// orcfeed import -o into a path that is a file.
TEST(OutputTransaction, AFileWhereAFolderShouldBeIsRefused) {
  const std::string dir = orc::testing::TempDir("tx_notdir");
  WriteFileAtomic(dir + "/certs", "a file");
  const std::string message = Message([&] { WriteFileAtomic(dir + "/certs/a.pb", "a"); });
  EXPECT_NE(message.find("certs/a.pb: cannot write: " + dir + "/certs is not a folder"),
            std::string::npos)
      << message;
}

TEST(OutputTransaction, AReadOnlyFolderIsRefused) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const std::string dir = orc::testing::TempDir("tx_ro");
  fs::create_directory(dir + "/ro");
  fs::permissions(dir + "/ro", fs::perms::owner_read | fs::perms::owner_exec);
  const std::string message = Message([&] {
    OutputTransaction out;
    out.Add(dir + "/cert.pb", "new");
    out.Add(dir + "/ro/cert.html", "<html>");
  });
  fs::permissions(dir + "/ro", fs::perms::owner_all);
  EXPECT_NE(message.find("cannot create a file in"), std::string::npos) << message;
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"ro"});
}

TEST(OutputTransaction, TwoOutputsWithOnePathAreRefused) {
  const std::string dir = orc::testing::TempDir("tx_same");
  const std::string message = Message([&] {
    OutputTransaction out;
    out.Add(dir + "/c.pb", "certificate");
    out.Add(dir + "/./c.pb", "<html>");
  });
  EXPECT_NE(message.find("given for two outputs"), std::string::npos) << message;
  EXPECT_TRUE(Entries(dir).empty());
}

// A rename that fails after others succeeded (a folder made in the way
// between writing and committing) takes the renamed ones back.
TEST(OutputTransaction, AFailedRenameTakesBackTheOutputsAlreadyRenamed) {
  const std::string dir = orc::testing::TempDir("tx_rename");
  const std::string message = Message([&] {
    OutputTransaction out;
    out.Add(dir + "/a.pb", "a");
    out.Add(dir + "/b.html", "b");
    fs::create_directory(dir + "/b.html");
    fs::create_directory(dir + "/b.html/keep");  // a non-empty folder cannot be replaced
    out.Commit();
  });
  EXPECT_NE(message.find("b.html: cannot write (rename failed"), std::string::npos) << message;
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"b.html"});
}

TEST(OutputTransaction, RemovesAStaleOutputOnlyAtCommit) {
  const std::string dir = orc::testing::TempDir("tx_remove");
  WriteFileAtomic(dir + "/left-out.txt", "stale");
  {
    OutputTransaction out;
    out.Add(dir + "/a.pb", "a");
    out.Remove(dir + "/left-out.txt");
    out.Remove(dir + "/never-there.txt");
    EXPECT_TRUE(fs::exists(dir + "/left-out.txt"));
  }  // not committed: nothing changes
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"left-out.txt"});
  OutputTransaction out;
  out.Add(dir + "/a.pb", "a");
  out.Remove(dir + "/left-out.txt");
  out.Commit();
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"a.pb"});
}

TEST(OutputTransaction, FlushesEachFolderOnce) {
  const std::string dir = orc::testing::TempDir("tx_sync");
  fs::create_directory(dir + "/sub");
  const int before = internal::folders_synced;
  OutputTransaction out;
  out.Add(dir + "/a.pb", "a");
  out.Add(dir + "/b.pb", "b");
  out.Add(dir + "/sub/c.pb", "c");
  out.Commit();
  EXPECT_EQ(internal::folders_synced - before, 2);
}

TEST(OutputTransaction, FilesAreReadableLikeAnyOther) {
  const std::string dir = orc::testing::TempDir("tx_mode");
  WriteFileAtomic(dir + "/a.pb", "a");
  const auto perms = fs::status(dir + "/a.pb").permissions();
  EXPECT_NE(perms & fs::perms::others_read, fs::perms::none);
}

// write(2) returning 0 sets no errno: the message must not report whatever
// errno an earlier call left.
ssize_t AcceptsNothing(int, const void*, size_t) { return 0; }

TEST(WriteAll, AWriteOfNothingIsAnErrorOfItsOwn) {
  errno = ENOENT;  // stale, from some earlier call
  const std::string message =
      Message([] { internal::WriteAll(1, "twelve bytes", "out.pb", AcceptsNothing); });
  EXPECT_NE(message.find("out.pb: write failed: the disk took no more bytes after 0 of 12"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find(std::strerror(ENOENT)), std::string::npos) << message;
}

ssize_t HalfAtATime(int, const void*, size_t size) { return ssize_t((size + 1) / 2); }

TEST(WriteAll, ShortWritesAreContinued) {
  EXPECT_NO_THROW(internal::WriteAll(1, "0123456789", "out.pb", HalfAtATime));
}

TEST(WriteAll, AFullDiskIsNamed) {
  const int fd = ::open("/dev/full", O_WRONLY);
  if (fd < 0) GTEST_SKIP() << "no /dev/full";
  const std::string full = Message([&] { internal::WriteAll(fd, "x", "out.pb", ::write); });
  ::close(fd);
  EXPECT_NE(full.find(std::strerror(ENOSPC)), std::string::npos) << full;
}

// A signal arriving between creating a temporary file and registering it
// for clean-up must not leave the file behind: the hook raises SIGTERM in
// exactly that window.
void RaiseTerm() { ::raise(SIGTERM); }

TEST(OutputTransactionDeathTest, ASignalRightAfterCreatingLeavesNoTemporary) {
  const std::string dir = orc::testing::TempDir("tx_signal_window");
  EXPECT_EXIT(
      {
        internal::after_create_hook = RaiseTerm;
        OutputTransaction out;
        out.Add(dir + "/a.pb", "a");
        std::_Exit(0);  // not reached: SIGTERM is delivered once registered
      },
      ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_TRUE(Entries(dir).empty());
}

TEST(OutputTransactionDeathTest, ASignalBeforeCommitLeavesNothing) {
  const std::string dir = orc::testing::TempDir("tx_signal");
  WriteFileAtomic(dir + "/a.pb", "old");
  EXPECT_EXIT(
      {
        OutputTransaction out;
        out.Add(dir + "/a.pb", "new");
        out.Add(dir + "/a.html", "new");
        ::raise(SIGINT);
        out.Commit();
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGINT), "");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"a.pb"});
  EXPECT_EQ(ReadFileBytes(dir + "/a.pb"), "old");
}

}  // namespace
}  // namespace orc::io
