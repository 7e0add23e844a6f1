// Runs the `tvsolve` tool as a child process, from an argument vector (no
// shell), so that a test can signal it, limit it, wait for it and read what it
// printed: for the tests of interrupts, kills, full disks and hard inputs.
#pragma once

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace tvsolve_test {

// A folder of its own for one test, removed with it.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "tvsolve-test-XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }
  // The names in the folder, hidden ones (temporaries) included.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : std::filesystem::directory_iterator(path_))
      out.push_back(entry.path().filename().string());
    return out;
  }

 private:
  std::string path_;
};

struct Finished {
  bool signaled = false;  // ended by a signal
  int code = -1;          // exit status, when not signaled
  int signal = 0;         // the signal, when signaled
  std::string text;       // stdout and stderr together
};

class CliProcess {
 public:
  // Starts `tvsolve ARGS…` with stdout and stderr into `output`. With
  // `file_size_limit` > 0 the child runs under RLIMIT_FSIZE (a full disk, in effect); with a
  // `folder`, in that folder.
  CliProcess(const std::vector<std::string>& args, std::string output, long file_size_limit = 0,
             const std::string& folder = {})
      : output_(std::move(output)) {
    std::vector<std::string> argv_text = {TVSOLVE_CLI_PATH};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    REQUIRE(pid_ >= 0);
    if (pid_ == 0) {  // the child: only async-signal-safe calls until exec
      const int fd = ::open(output_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0) ::_exit(120);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      if (file_size_limit > 0) {
        const rlimit limit{static_cast<rlim_t>(file_size_limit),
                           static_cast<rlim_t>(file_size_limit)};
        ::setrlimit(RLIMIT_FSIZE, &limit);
      }
      if (!folder.empty() && ::chdir(folder.c_str()) != 0) ::_exit(122);
      ::execv(argv[0], argv.data());
      ::_exit(121);
    }
  }
  ~CliProcess() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  CliProcess(const CliProcess&) = delete;
  CliProcess& operator=(const CliProcess&) = delete;

  void signal(int sig) const { REQUIRE(::kill(pid_, sig) == 0); }

  Finished wait() {
    int status = 0;
    REQUIRE(::waitpid(pid_, &status, 0) == pid_);
    done_ = true;
    Finished f;
    f.signaled = WIFSIGNALED(status);
    f.signal = f.signaled ? WTERMSIG(status) : 0;
    f.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(output_);
    std::stringstream text;
    text << in.rdbuf();
    f.text = text.str();
    return f;
  }

 private:
  std::string output_;
  pid_t pid_ = -1;
  bool done_ = false;
};

// Runs `tvsolve ARGS…` to its end.
inline Finished run_cli_process(const std::vector<std::string>& args, const std::string& output,
                                long file_size_limit = 0, const std::string& folder = {}) {
  CliProcess p(args, output, file_size_limit, folder);
  return p.wait();
}

// Polls `ready` every 10 ms for at most `seconds`; true when it became true.
inline bool wait_until(const std::function<bool()>& ready, double seconds = 60.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ready();
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace tvsolve_test
