// No lost work, through the tool: a run killed with SIGKILL resumes from its
// checkpoint to the uninterrupted run's rows, bit for bit; SIGINT and SIGTERM
// stop a run cleanly (trace, summary, checkpoint, exit 130); a second signal
// kills it with its temporaries removed; a checkpoint that cannot be written
// stops the run and leaves the previous one intact.
#include "cli_process.hpp"

#include "tvsolve/checkpoint.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

namespace {

using tvsolve_test::CliProcess;
using tvsolve_test::Finished;
using tvsolve_test::read_text;
using tvsolve_test::run_cli_process;
using tvsolve_test::ScratchFolder;
using tvsolve_test::wait_until;

// A run of about a second: 4000 samples of a 60 x 80 system under random noise.
const std::vector<std::string> kRun = {
    "run", "--problem", "paper-linear", "--m",    "60", "--n",  "80", "--stepper",
    "mni", "--noise",   "uniform:0,2",  "--seed", "4",  "--tf", "40"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The checkpoint's next sample, or -1 while there is none (a checkpoint is never half-written).
long next_sample(const std::string& path) {
  const std::string text = read_text(path);
  if (text.empty()) return -1;
  return tvsolve::parse_checkpoint(text, path).progress.next_sample;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end - start));
    start = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

// The summary line that states the MSSRE and its window.
std::string mssre_line(const std::string& output) {
  for (const std::string& line : lines(output))
    if (line.find("MSSRE") != std::string::npos) return line;
  return "";
}

bool holds_temporary(const ScratchFolder& dir) {
  const auto names = dir.names();
  return std::any_of(names.begin(), names.end(),
                     [](const std::string& n) { return n.find(".tmp-") != std::string::npos; });
}

}  // namespace

TEST_CASE("a run killed with SIGKILL resumes to the uninterrupted run's rows, bit for bit",
          "[checkpoint][cli][signal][long]") {
  ScratchFolder dir;
  const Finished full =
      run_cli_process(with(kRun, {"--trace", dir / "full.csv"}), dir / "full.out");
  REQUIRE(full.code == 0);
  const std::vector<std::string> full_rows = lines(read_text(dir / "full.csv"));
  REQUIRE(full_rows.size() == 4001);

  const std::string checkpoint = dir / "run.ckpt";
  {
    CliProcess killed(with(kRun, {"--checkpoint", checkpoint, "--checkpoint-every", "300",
                                  "--trace", dir / "part.csv"}),
                      dir / "killed.out");
    REQUIRE(wait_until([&] { return next_sample(checkpoint) >= 900; }));
    killed.signal(SIGKILL);
    const Finished f = killed.wait();
    REQUIRE(f.signaled);  // it was killed mid-way, not finished
    CHECK(f.signal == SIGKILL);
  }
  CHECK_FALSE(std::filesystem::exists(dir / "part.csv"));  // never half-written
  const long k0 = next_sample(checkpoint);
  CHECK(k0 % 300 == 0);

  const Finished resumed = run_cli_process(
      {"run", "--resume", checkpoint, "--trace", dir / "rest.csv"}, dir / "rest.out");
  REQUIRE(resumed.code == 0);
  CHECK_THAT(resumed.text, Catch::Contains("(resumed at k = " + std::to_string(k0) + ")") &&
                               Catch::Contains("samples 4000, updates 3999") &&
                               Catch::Contains("rows from k = " + std::to_string(k0)));
  CHECK(mssre_line(resumed.text) == mssre_line(full.text));
  const std::vector<std::string> rest = lines(read_text(dir / "rest.csv"));
  REQUIRE(rest.size() == full_rows.size() - static_cast<std::size_t>(k0));
  CHECK(rest[0] == full_rows[0]);  // the header
  CHECK(std::equal(rest.begin() + 1, rest.end(), full_rows.begin() + 1 + k0));
}

TEST_CASE("a kill during a checkpoint write leaves a whole checkpoint",
          "[checkpoint][cli][signal]") {
  ScratchFolder dir;
  const std::string checkpoint = dir / "run.ckpt";
  long last = -1;
  for (int attempt = 0; attempt < 3; ++attempt) {  // a write at every sample: kills land in writes
    CliProcess p(with(kRun, {"--checkpoint", checkpoint, "--checkpoint-every", "1"}),
                 dir / "p.out");
    REQUIRE(wait_until([&] { return next_sample(checkpoint) > last + 20 + 13 * attempt; }));
    p.signal(SIGKILL);
    REQUIRE(p.wait().signaled);
    const long now = next_sample(checkpoint);  // parses: hash and every record intact
    CHECK(now > last);
    last = now;
  }
}

TEST_CASE("SIGINT and SIGTERM stop a run cleanly: trace, summary, checkpoint, exit 130",
          "[checkpoint][cli][signal][long]") {
  ScratchFolder reference;
  const Finished full =
      run_cli_process(with(kRun, {"--trace", reference / "full.csv"}), reference / "f.out");
  REQUIRE(full.code == 0);
  for (const int sig : {SIGINT, SIGTERM}) {
    INFO("signal " << sig);
    ScratchFolder dir;
    const std::string checkpoint = dir / "run.ckpt";
    CliProcess p(with(kRun, {"--checkpoint", checkpoint, "--checkpoint-every", "500", "--trace",
                             dir / "first.csv"}),
                 dir / "p.out");
    REQUIRE(wait_until([&] { return next_sample(checkpoint) >= 500; }));
    p.signal(sig);
    const Finished f = p.wait();
    REQUIRE_FALSE(f.signaled);
    CHECK(f.code == 130);
    CHECK_THAT(f.text, Catch::Contains("tvsolve: interrupted") &&
                           Catch::Contains("stopped early") &&
                           Catch::Contains("continue with `tvsolve run --resume " + checkpoint));
    const std::vector<std::string> first = lines(read_text(dir / "first.csv"));
    const long k0 = next_sample(checkpoint);
    CHECK(static_cast<long>(first.size()) == k0 + 1);  // the checkpoint is where the trace stops
    CHECK_FALSE(holds_temporary(dir));
    const Finished rest = run_cli_process(
        {"run", "--resume", checkpoint, "--trace", dir / "rest.csv"}, dir / "r.out");
    CHECK(rest.code == 0);
    std::vector<std::string> joined = first;
    const std::vector<std::string> tail = lines(read_text(dir / "rest.csv"));
    joined.insert(joined.end(), tail.begin() + 1, tail.end());
    CHECK(joined == lines(read_text(reference / "full.csv")));
    CHECK(mssre_line(rest.text) == mssre_line(full.text));
  }
}

TEST_CASE("a second signal ends the run at once and removes its temporaries", "[cli][signal]") {
  ScratchFolder dir;
  // Updates of a second or more each (a 2000 x 2600 system): the first signal's stop is far
  // away. The trace's temporary appears just before the first sample; the pause lets the run
  // reach its first update, so that the first signal does not stop it before any (a race the
  // test once lost on a quiet machine).
  CliProcess p({"run", "--m", "2000", "--n", "2600", "--tf", "1", "--trace", dir / "t.csv"},
               dir / "p.out");
  REQUIRE(wait_until([&] { return holds_temporary(dir); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  p.signal(SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  p.signal(SIGINT);
  const Finished f = p.wait();
  CHECK(f.signaled);
  CHECK(f.signal == SIGINT);
  std::vector<std::string> names = dir.names();
  CHECK(names == std::vector<std::string>{"p.out"});
}

TEST_CASE("a checkpoint that cannot be written stops the run; the previous one stays intact",
          "[checkpoint][cli]") {
  ScratchFolder dir;
  const std::string checkpoint = dir / "run.ckpt";
  // A checkpoint of the small default run, then the same path for a larger run whose
  // checkpoint exceeds a 16 KiB file-size limit (as a full disk would refuse it).
  const Finished small = run_cli_process(
      {"run", "--tf", "3", "--checkpoint", checkpoint, "--checkpoint-every", "100"}, dir / "s.out");
  REQUIRE(small.code == 0);
  const std::string before = read_text(checkpoint);
  REQUIRE(before.size() < 16384);
  const Finished f =
      run_cli_process({"run", "--m", "400", "--n", "600", "--tf", "3", "--checkpoint", checkpoint,
                       "--checkpoint-every", "20", "--trace", dir / "t.csv"},
                      dir / "f.out", 16384);
  CHECK(f.code == 1);
  CHECK_THAT(f.text, Catch::Contains("tvsolve: error: cannot write checkpoint file '" + checkpoint +
                                     "': File too large; the run stopped") &&
                         Catch::Contains("tvsolve: interrupted"));
  CHECK(read_text(checkpoint) == before);
  CHECK(lines(read_text(dir / "t.csv")).size() == 22);  // the rows up to the stop, kept
  CHECK_FALSE(holds_temporary(dir));
}

TEST_CASE("SIGINT and SIGTERM stop a batch: its rows written, the rest marked, exit 130",
          "[cli][signal][batch]") {
  for (const int sig : {SIGINT, SIGTERM}) {
    INFO("signal " << sig);
    ScratchFolder dir;
    // About 20 s of runs on one thread; the signal comes long before the end.
    CliProcess p({"batch", "--runs", "5000", "--threads", "1", "--tf", "10", "--out", dir / "b.csv"},
                 dir / "p.out");
    // The handler is installed once the batch's points are checked, milliseconds after the start.
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    p.signal(sig);
    const Finished f = p.wait();
    INFO(f.text);
    REQUIRE_FALSE(f.signaled);
    CHECK(f.code == 130);
    const std::string rows = read_text(dir / "b.csv");
    CHECK_THAT(rows, Catch::Contains(",completed,") && Catch::Contains(",interrupted,"));
    CHECK_FALSE(holds_temporary(dir));
  }
}
