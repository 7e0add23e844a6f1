#include "tvsolve/input_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace tvsolve {
namespace {

// What a non-regular file is, for the refusal.
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

}  // namespace

std::string read_file(const std::string& path, std::uint64_t max_bytes, const std::string& what) {
  const std::string name = what + " '" + path + "'";
  // O_NONBLOCK: opening a FIFO does not wait for a writer (it is refused below).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw std::invalid_argument("cannot read " + name + ": " + std::strerror(errno));
  struct stat st {};
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = std::strerror(errno);
  } else if (!S_ISREG(st.st_mode)) {  // /dev/zero would never end
    why = std::string("it is ") + kind_of(st.st_mode);
  } else if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    why = std::to_string(st.st_size) + " bytes is more than the " + std::to_string(max_bytes) +
          " allowed";
  }
  // Read to the end, not to st_size: a file that grows while read (or a /proc file, of
  // size 0) is read as it is, and still refused past max_bytes.
  std::string content;
  if (why.empty()) {
    content.resize(static_cast<std::size_t>(st.st_size) + 1);
    std::size_t done = 0;
    while (true) {
      if (done == content.size()) {
        if (done > max_bytes) {
          why = "it holds more than the " + std::to_string(max_bytes) + " bytes allowed";
          break;
        }
        content.resize(std::min<std::uint64_t>(2 * content.size() + 4096, max_bytes + 1));
      }
      const ssize_t n = ::read(fd, content.data() + done, content.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) why = std::strerror(errno);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    content.resize(done);
  }
  ::close(fd);
  if (!why.empty()) throw std::invalid_argument("cannot read " + name + ": " + why);
  return content;
}

}  // namespace tvsolve
