#pragma once

#include <sys/types.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace orc::io {

// The outputs of one run of a tool, written all or nothing. Add() writes
// each output to a temporary file in its own folder (flushed to disk);
// Commit() renames them all over their paths and flushes the folders. Until
// Commit() no output path is touched, so a failed write, an exception, or
// SIGINT, SIGTERM or SIGHUP leaves every output as it was and removes every
// temporary file. Commit() holds those signals back while it renames, so a
// signal there lands after all the renames. Should a rename itself fail,
// the outputs already renamed are removed again: a run leaves all its
// outputs or none. Errors throw InputError naming the path.
class OutputTransaction {
 public:
  OutputTransaction();
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  // Writes bytes to a temporary file that Commit() renames to path.
  void Add(const std::string& path, std::string_view bytes);
  // Removes path at Commit() if it exists (a stale output of an earlier run).
  void Remove(const std::string& path);
  void Commit();

  size_t size() const { return pending_.size(); }

 private:
  struct Pending;
  std::vector<std::unique_ptr<Pending>> pending_;
  std::vector<std::string> removals_;
  bool committed_ = false;
};

// One output written the same way.
void WriteFileAtomic(const std::string& path, std::string_view bytes);

namespace internal {
// The write(2) the outputs go through, replaceable by tests (a device that
// accepts nothing, a full disk).
using WriteFunction = ssize_t (*)(int fd, const void* data, size_t size);
// Writes all of bytes to fd with write, retrying on EINTR and short writes;
// InputError naming path when write fails or accepts nothing.
void WriteAll(int fd, std::string_view bytes, const std::string& path, WriteFunction write);
// Called between creating a temporary file and registering it for clean-up;
// a test raises a signal there. Null in the tools.
extern void (*after_create_hook)();
// Folders flushed to disk after renames so far, for the tests.
extern int folders_synced;
// Temporary files registered for removal on a signal, for the tests.
int RegisteredTemporaries();
}  // namespace internal

}  // namespace orc::io
