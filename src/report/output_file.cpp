#include "tvsolve/report/output_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

namespace tvsolve::report {
namespace {

// The temporaries open now, for remove_temporaries_now(). A slot is free (0),
// being filled or emptied (1), or holds a path a signal handler may unlink (2).
// Fixed storage: a handler may not allocate or take locks.
constexpr int kSlots = 64;
constexpr std::size_t kSlotPath = 4096;
struct Slot {
  std::atomic<int> state{0};
  char path[kSlotPath];
};
Slot g_slots[kSlots];

int hold_slot(const std::string& path) {
  if (path.size() >= kSlotPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(2);
    return i;
  }
  return -1;  // more than kSlots open at once: this one is removed by its destructor only
}

void release_slot(int slot) {
  if (slot < 0) return;
  g_slots[slot].state.store(1);
  g_slots[slot].state.store(0);
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

// What a non-regular file is, for the refusal; empty for a regular file.
const char* kind_of(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

// The checks that need no file of ours: the target and its folder as they are.
void inspect(const std::string& path, const std::string& what) {
  const std::string name = what + " " + quoted(path);
  if (path.empty()) throw UnusableOutputPath(what + ": the path is empty");
  if (path.back() == '/') throw UnusableOutputPath(name + " names a folder, not a file");
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    const char* kind = kind_of(st.st_mode);
    if (*kind)
      throw UnusableOutputPath(name + " is " + kind +
                               "; refusing to replace it (give a regular file)");
  } else if (errno != ENOENT && errno != ENOTDIR) {  // ENOTDIR: the folder check says which
    throw UnusableOutputPath(name + ": " + std::strerror(errno));
  }
  const std::string folder = folder_of(path);
  if (::stat(folder.c_str(), &st) != 0) {
    const int error = errno;
    if (error == ENOENT)
      throw UnusableOutputPath(name + ": folder " + quoted(folder) + " does not exist");
    if (error == ENOTDIR)
      throw UnusableOutputPath(name + ": " + quoted(folder) + " lies under a file, not a folder");
    throw UnusableOutputPath(name + ": folder " + quoted(folder) + ": " + std::strerror(error));
  }
  if (!S_ISDIR(st.st_mode))
    throw UnusableOutputPath(name + ": " + quoted(folder) + " is not a folder");
}

std::atomic<unsigned> g_counter{0};

}  // namespace

OutputFile::OutputFile(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  inspect(path_, what_);
  const std::string folder = folder_of(path_);
  std::string base = path_.substr(path_.find_last_of('/') + 1);
  if (base.size() > 180) base.resize(180);  // the temporary's name must stay under NAME_MAX
  for (int attempt = 0; fd_ < 0; ++attempt) {
    temporary_ = folder + "/." + base + ".tmp-" + std::to_string(::getpid()) + "-" +
                 std::to_string(g_counter.fetch_add(1));
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd_ >= 0) break;
    const int error = errno;
    if (error == EINTR || (error == EEXIST && attempt < 100)) continue;
    temporary_.clear();
    throw UnusableOutputPath(what_ + " " + quoted(path_) + ": cannot create a file in folder " +
                             quoted(folder) + ": " + std::strerror(error));
  }
  // A replaced file keeps its mode (a trace made group-readable stays so).
  struct stat target {};
  if (::stat(path_.c_str(), &target) == 0 && S_ISREG(target.st_mode))
    (void)::fchmod(fd_, target.st_mode & 07777);
  slot_ = hold_slot(temporary_);
  buffer_.reserve(1 << 16);
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  release_slot(slot_);
  slot_ = -1;
  temporary_.clear();
}

void OutputFile::fail(const std::string& doing, int error) {
  discard();
  throw OutputError("cannot " + doing + " " + what_ + " " + quoted(path_) + ": " +
                    std::strerror(error));
}

void OutputFile::write(std::string_view data) {
  if (fd_ < 0)
    throw std::logic_error(what_ + " " + quoted(path_) + " written after commit or a failed write");
  buffer_.append(data);
  bytes_ += data.size();
  if (buffer_.size() >= (1u << 16)) flush();
}

void OutputFile::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write", n < 0 ? errno : EIO);
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void OutputFile::commit() {
  if (fd_ < 0) throw std::logic_error(what_ + " " + quoted(path_) + " committed twice");
  flush();
  if (::fsync(fd_) != 0) fail("sync", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("close", errno);
  // The target may have been replaced by something else while we wrote.
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && *kind_of(st.st_mode)) {
    discard();
    throw OutputError(what_ + " " + quoted(path_) + " became " + kind_of(st.st_mode) +
                      " during the run; refusing to replace it");
  }
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) fail("rename the temporary onto", errno);
  temporary_.clear();  // it is the target now
  release_slot(slot_);
  slot_ = -1;
  // The rename is durable once the folder is synced (some file systems refuse: no matter).
  const int folder = ::open(folder_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder >= 0) {
    ::fsync(folder);
    ::close(folder);
  }
}

void remove_temporaries_now() noexcept {
  for (Slot& slot : g_slots)
    if (slot.state.load() == 2) ::unlink(slot.path);
}

void check_output_path(const std::string& path, const std::string& what) {
  OutputFile probe(path, what);  // creates and, on destruction, removes a temporary
}

const std::string& checked_file_stem(const std::string& stem, const std::string& what) {
  auto refuse = [&](const std::string& why) -> const std::string& {
    throw std::invalid_argument(what + " '" + stem + "' " + why);
  };
  if (stem.empty()) throw std::invalid_argument(what + " is empty");
  if (stem.size() > 200) return refuse("is longer than 200 bytes");
  if (stem.find('/') != std::string::npos)
    return refuse("contains '/': it names a file inside the output folder, not a path");
  if (stem.front() == '.')
    return refuse("starts with '.': a hidden file, or a way out of the folder");
  for (unsigned char c : stem)
    if (c < 0x20 || c == 0x7f) return refuse("contains a control character");
  return stem;
}

double free_bytes_beside(const std::string& path) {
  struct statvfs fs {};
  if (::statvfs(folder_of(path).c_str(), &fs) != 0) return -1.0;
  return static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
}

}  // namespace tvsolve::report
