// Output files are absent or complete: unique temporaries, refused targets,
// write errors reported, nothing left behind (report/output_file.hpp).
#include "cli_process.hpp"

#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/output_file.hpp"
#include "tvsolve/report/output_plan.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using tvsolve::report::OutputError;
using tvsolve::report::OutputFile;
using tvsolve::report::UnusableOutputPath;
using tvsolve_test::read_text;
using tvsolve_test::ScratchFolder;

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

bool is_symlink(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

}  // namespace

TEST_CASE("a file is written through a unique temporary beside it", "[files]") {
  ScratchFolder dir;
  const std::string target = dir / "out.csv";
  write(target + ".tmp", "someone else's");  // the old fixed name is no longer touched
  {
    OutputFile a(target), b(target);
    CHECK(a.temporary_path() != b.temporary_path());
    CHECK(a.temporary_path().rfind(dir.path() + "/.out.csv.tmp-", 0) == 0);
    a.write("from a\n");
    b.write("from b\n");
    CHECK_FALSE(std::filesystem::exists(target));  // nothing until a commit
    a.commit();
    CHECK(read_text(target) == "from a\n");
    b.commit();  // the last commit wins, whole
    CHECK(read_text(target) == "from b\n");
  }
  CHECK(read_text(target + ".tmp") == "someone else's");
  std::vector<std::string> names = dir.names();
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"out.csv", "out.csv.tmp"});
}

TEST_CASE("an uncommitted file leaves nothing behind, and a committed one keeps its mode",
          "[files]") {
  ScratchFolder dir;
  const std::string target = dir / "report.md";
  try {
    OutputFile file(target);
    file.write(std::string(200000, 'x'));  // past the buffer: some of it is on disk
    throw std::runtime_error("the computation failed");
  } catch (const std::runtime_error&) {
  }
  CHECK(dir.names().empty());
  // The previous content survives an abandoned rewrite.
  tvsolve::report::write_file_atomically(target, "version 1\n");
  {
    OutputFile rewrite(target);
    rewrite.write("version 2, half");
  }
  CHECK(read_text(target) == "version 1\n");
  CHECK(dir.names() == std::vector<std::string>{"report.md"});
  // Made with mode 0666 less the umask, as any file the user creates.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  REQUIRE(::stat(target.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == (0666 & ~mask));
}

TEST_CASE("a replaced file keeps its mode", "[files]") {
  ScratchFolder dir;
  const std::string target = dir / "trace.csv";
  tvsolve::report::write_file_atomically(target, "version 1\n");
  // Modes no umask gives a new file: group-readable only, and owner-only.
  for (const mode_t mode : {mode_t{0640}, mode_t{0600}, mode_t{0604}}) {
    INFO("mode " << std::oct << mode);
    REQUIRE(::chmod(target.c_str(), mode) == 0);
    tvsolve::report::write_file_atomically(target, "version 2\n");
    struct stat st {};
    REQUIRE(::stat(target.c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == mode);
    CHECK(read_text(target) == "version 2\n");
  }
}

TEST_CASE("an output folder is checked before any work", "[files][output-plan]") {
  using tvsolve::report::OutputPlan;
  ScratchFolder dir;
  write(dir / "file", "x");
  auto refused = [](const std::string& path, const std::string& message) {
    INFO(path);
    CHECK_THROWS_AS(OutputPlan().folder("--out folder", path).check(), UnusableOutputPath);
    CHECK_THROWS_WITH(OutputPlan().folder("--out folder", path).check(), message);
  };
  refused("", "--out folder: the path is empty");
  refused(dir / "file", "--out folder '" + (dir / "file") + "' is not a folder");
  refused(dir / "file/sub/deeper",
          "--out folder '" + (dir / "file/sub/deeper") + "': '" + (dir / "file") +
              "' is not a folder");
  // Missing folders are made, however deep; an existing one is written into.
  CHECK_NOTHROW(OutputPlan().folder("--out folder", dir / "a/b/c").check());
  CHECK_NOTHROW(OutputPlan().folder("--out folder", dir.path()).check());
  CHECK(dir.names() == std::vector<std::string>{"file"});  // the check made nothing
  // The same path as another output, in either order.
  CHECK_THROWS_WITH(
      OutputPlan().output("--json file", dir / "r").folder("--out folder", dir / "r").check(),
      "--json file and --out folder name the same file '" + (dir / "r") +
          "': give each output a file of its own");
  if (::geteuid() != 0) {  // root writes anywhere
    const std::string locked = dir / "locked";
    std::filesystem::create_directory(locked);
    ::chmod(locked.c_str(), 0500);
    CHECK_THROWS_WITH(OutputPlan().folder("--out folder", locked + "/new").check(),
                      Catch::Contains("cannot make it in '" + locked + "'"));
    ::chmod(locked.c_str(), 0700);
  }
}

TEST_CASE("a target that is not a regular file is refused, never replaced", "[files]") {
  ScratchFolder dir;
  write(dir / "real.csv", "kept");
  REQUIRE(::symlink((dir / "real.csv").c_str(), (dir / "link.csv").c_str()) == 0);
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0644) == 0);
  std::filesystem::create_directory(dir / "folder");
  write(dir / "plain", "a file");
  for (const auto& [path, message] : std::initializer_list<std::pair<std::string, std::string>>{
           {dir / "link.csv", "is a symbolic link; refusing to replace it"},
           {dir / "fifo", "is a FIFO; refusing to replace it"},
           {dir / "folder", "is a directory; refusing to replace it"},
           {"/dev/null", "is a device; refusing to replace it"},
           {dir / "folder/", "names a folder, not a file"},
           {dir / "missing/x.csv", "folder '" + dir.path() + "/missing' does not exist"},
           {dir / "plain/x.csv", "'" + dir.path() + "/plain' is not a folder"},
           {"/proc/x.csv", "cannot create a file in folder '/proc'"},
           {"", "the path is empty"}}) {
    INFO(path);
    CHECK_THROWS_AS(tvsolve::report::write_file_atomically(path, "new"), UnusableOutputPath);
    CHECK_THROWS_WITH(tvsolve::report::write_file_atomically(path, "new", "trace file"),
                      Catch::StartsWith("trace file") && Catch::Contains(message));
    CHECK_THROWS_AS(tvsolve::CsvTraceWriter(path), UnusableOutputPath);
  }
  CHECK(is_symlink(dir / "link.csv"));
  CHECK(read_text(dir / "real.csv") == "kept");
  CHECK(std::filesystem::is_fifo(dir / "fifo"));
  CHECK(read_text(dir / "plain") == "a file");
  std::vector<std::string> names = dir.names();
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"fifo", "folder", "link.csv", "plain", "real.csv"});
}

TEST_CASE("a target swapped for a symlink during the write is not replaced", "[files]") {
  ScratchFolder dir;
  const std::string target = dir / "trace.csv";
  OutputFile file(target);
  file.write("rows\n");
  REQUIRE(::symlink("/etc/passwd", target.c_str()) == 0);
  CHECK_THROWS_WITH(file.commit(), Catch::Contains("became a symbolic link during the run"));
  CHECK(is_symlink(target));
  CHECK(dir.names() == std::vector<std::string>{"trace.csv"});
}

TEST_CASE("write errors are reported with the system's reason", "[files]") {
  ScratchFolder dir;
  // A file-size limit fails write() with EFBIG as a full disk fails it with ENOSPC;
  // the child process ignores SIGXFSZ (as the tool does) and reports what it got.
  const std::string target = dir / "big.csv";
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 10;
    try {
      OutputFile file(target, "trace file");
      file.write(std::string(1 << 20, 'x'));
      file.commit();
    } catch (const OutputError& e) {
      const std::string what = e.what();
      code = what.find("cannot write trace file '" + target + "': File too large") == 0 ? 0 : 11;
    }
    ::_exit(code);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(dir.names().empty());  // the partial temporary was removed
}

TEST_CASE("the temporaries of a dying process are removed by its signal handler", "[files]") {
  ScratchFolder dir;
  OutputFile a(dir / "a.csv"), b(dir / "b.csv");
  a.write("partial");
  CHECK(dir.names().size() == 2);
  tvsolve::report::remove_temporaries_now();  // what the handler of SIGINT/SIGTERM calls
  CHECK(dir.names().empty());
}

TEST_CASE("a file stem joined to an output folder cannot leave it", "[files]") {
  using tvsolve::report::checked_file_stem;
  CHECK(checked_file_stem("study-order-rotation2x2") == "study-order-rotation2x2");
  CHECK(checked_file_stem("a b (2)") == "a b (2)");
  for (const auto& [stem, message] : std::initializer_list<std::pair<std::string, const char*>>{
           {"../x", "contains '/'"},
           {"a/b", "contains '/'"},
           {"/etc/passwd", "contains '/'"},
           {"..", "starts with '.'"},
           {".", "starts with '.'"},
           {".hidden", "starts with '.'"},
           {"", "--name is empty"},
           {"tab\there", "control character"},
           {std::string(201, 'a'), "longer than 200 bytes"}}) {
    INFO(stem);
    CHECK_THROWS_WITH(checked_file_stem(stem), Catch::Contains(message));
  }
}

TEST_CASE("an input file is read whole, or refused with the reason", "[files]") {
  using tvsolve::report::read_file;
  ScratchFolder dir;
  write(dir / "in.txt", "content\n");
  CHECK(read_file(dir / "in.txt", 100) == "content\n");
  CHECK_THROWS_WITH(
      read_file(dir / "in.txt", 4, "checkpoint"),
      Catch::Contains("cannot read checkpoint") && Catch::Contains("8 bytes is more than the 4"));
  CHECK_THROWS_WITH(read_file(dir / "none", 100, "checkpoint"),
                    Catch::Contains("No such file or directory"));
  CHECK_THROWS_WITH(read_file(dir.path(), 100), Catch::Contains("it is a directory"));
  CHECK(tvsolve::report::free_bytes_beside(dir / "in.txt") > 0);
}
