#include "lib/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

#include "lib/core/error.h"
#include "lib/io/output_paths.h"

namespace orc::io {
namespace internal {
void (*after_create_hook)() = nullptr;
int folders_synced = 0;
}  // namespace internal

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// The temporary files to remove on a signal. Changed only while the signals
// are blocked, so the handler never sees it half-changed; never destroyed,
// so a signal during exit still finds it.
std::vector<std::string>& Registry() {
  static auto* registry = new std::vector<std::string>;
  return *registry;
}

extern "C" void RemoveTemporariesAndDie(int signal_number) {
  for (const std::string& path : Registry()) ::unlink(path.c_str());
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

void InstallHandlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  for (int s : kSignals) {
    struct sigaction old {};
    ::sigaction(s, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // nohup and the like: leave ignored
    struct sigaction action {};
    action.sa_handler = RemoveTemporariesAndDie;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
}

// Holds SIGINT, SIGTERM and SIGHUP back for its lifetime; one that arrives
// meanwhile is delivered when it ends.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kSignals) sigaddset(&set, s);
    ::sigprocmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsHeld() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_;
};

void Unregister(const std::string& temp) {
  auto& r = Registry();
  r.erase(std::remove(r.begin(), r.end(), temp), r.end());
}

std::string Folder(const std::string& path) {
  const size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string Errno() { return std::strerror(errno); }

mode_t FileMode() {
  // Outputs are readable like any other file (mkstemp makes them 0600).
  static const mode_t mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
  }();
  return mode;
}

// Flushes a folder's entries (the renames into it) to disk. File systems
// that cannot sync a folder say EINVAL; nothing more can be done there.
bool SyncFolder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;
  ::close(fd);
  if (ok) ++internal::folders_synced;
  return ok;
}

}  // namespace

namespace internal {

void WriteAll(int fd, std::string_view bytes, const std::string& path, WriteFunction write) {
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, 0, "write failed: " + Errno());
    if (n == 0) {
      // write(2) sets no errno when it accepts nothing; say what happened.
      throw InputError(path, 0,
                       "write failed: the disk took no more bytes after " +
                           std::to_string(bytes.size() - left) + " of " +
                           std::to_string(bytes.size()) + " (full, or over quota?)");
    }
    p += n;
    left -= size_t(n);
  }
}

int RegisteredTemporaries() {
  SignalsHeld held;
  return int(Registry().size());
}

}  // namespace internal

struct OutputTransaction::Pending {
  std::string path, temp, key;
  ~Pending() {
    if (temp.empty()) return;
    SignalsHeld held;
    ::unlink(temp.c_str());
    Unregister(temp);
  }
};

OutputTransaction::OutputTransaction() { InstallHandlers(); }

OutputTransaction::~OutputTransaction() = default;

void OutputTransaction::Add(const std::string& path, std::string_view bytes) {
  Check(!committed_, "OutputTransaction::Add after Commit");
  if (path.empty() || path.back() == '/') {
    throw InputError(path, 0, "is not a file name — expected a path to a file");
  }
  auto pending = std::make_unique<Pending>();
  pending->path = path;
  pending->key = PathKey(path);
  for (const auto& other : pending_) {
    if (other->key == pending->key) {
      throw InputError(path, 0, "given for two outputs — each output needs its own file");
    }
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw InputError(path, 0, "is a folder — expected a path to a file to write");
  }
  const std::string folder = Folder(path);
  std::string pattern = folder + "/." + BaseName(path) + ".tmp.XXXXXX";
  int fd = -1;
  {
    // Created and registered with the signals held, so that no signal can
    // leave the file behind unregistered.
    SignalsHeld held;
    fd = ::mkstemp(pattern.data());
    if (fd < 0) {
      const std::string why = errno == ENOENT ? "the folder " + folder + " does not exist"
                              : errno == ENOTDIR
                                  ? folder + " is not a folder"
                                  : "cannot create a file in " + folder + ": " + Errno();
      throw InputError(path, 0, "cannot write: " + why);
    }
    if (internal::after_create_hook) internal::after_create_hook();
    Registry().push_back(pattern);
    pending->temp = pattern;
  }
  auto fail = [&](const std::string& what) {
    const std::string why = Errno();
    ::close(fd);
    throw InputError(path, 0, what + ": " + why);
  };
  try {
    internal::WriteAll(fd, bytes, path, ::write);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::fchmod(fd, FileMode()) != 0) fail("cannot set the file mode");
  if (::fsync(fd) != 0) fail("flush to disk failed");
  if (::close(fd) != 0) throw InputError(path, 0, "close failed: " + Errno());
  pending_.push_back(std::move(pending));
}

void OutputTransaction::Remove(const std::string& path) {
  Check(!committed_, "OutputTransaction::Remove after Commit");
  removals_.push_back(path);
}

void OutputTransaction::Commit() {
  Check(!committed_, "OutputTransaction committed twice");
  committed_ = true;
  SignalsHeld held;
  std::vector<std::string> folders;
  for (size_t i = 0; i < pending_.size(); ++i) {
    Pending& p = *pending_[i];
    if (::rename(p.temp.c_str(), p.path.c_str()) != 0) {
      const std::string why = Errno();
      // All or none: take back the outputs already in place.
      for (size_t j = 0; j < i; ++j) ::unlink(pending_[j]->path.c_str());
      throw InputError(
          p.path, 0,
          "cannot write (rename failed: " + why + ")" +
              (i > 0 ? "; the " + std::to_string(i) + " outputs already renamed were removed again"
                     : ""));
    }
    Unregister(p.temp);
    p.temp.clear();
    folders.push_back(Folder(p.path));
  }
  for (const std::string& path : removals_) {
    if (::unlink(path.c_str()) == 0 || errno == ENOENT) {
      folders.push_back(Folder(path));
      continue;
    }
    const std::string why = Errno();
    for (const auto& p : pending_) ::unlink(p->path.c_str());
    throw InputError(path, 0, "cannot remove this stale output: " + why);
  }
  std::sort(folders.begin(), folders.end());
  folders.erase(std::unique(folders.begin(), folders.end()), folders.end());
  for (const std::string& folder : folders) {
    if (SyncFolder(folder)) continue;
    const std::string why = Errno();
    for (const auto& p : pending_) ::unlink(p->path.c_str());
    throw InputError(folder, 0,
                     "cannot flush the folder to disk (" + why + "); its new outputs were removed");
  }
}

void WriteFileAtomic(const std::string& path, std::string_view bytes) {
  OutputTransaction out;
  out.Add(path, bytes);
  out.Commit();
}

}  // namespace orc::io
