// A batch cut into shards (experiments/batch_shards.hpp, `tvsolve batch --shard K/N`,
// `tvsolve batch-merge`): the merged CSV is the one-process CSV byte for byte, whatever the
// sharding and the threads; shards that do not make one batch are refused with one line.
#include "cli_runner.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/batch_shards.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace tvsolve;

namespace {

// The paper's system under random noise over a grid of two gains, five seeds a point: 10 runs,
// which 3 shards do not divide.
BatchSpec small_batch() {
  BatchSpec spec;
  spec.base.problem = "paper-linear";
  spec.base.stepper = "mni";
  spec.base.backend = "cholesky";
  spec.base.noise = {"uniform:0,2"};
  spec.base.seed = 5;
  spec.base.options.tf = 1.0;
  spec.grid = {parse_grid_axis("theta=0.1,0.25")};
  spec.runs = 5;
  return spec;
}

std::string shard_file(BatchSpec spec, const BatchSlice& slice, int threads = 1) {
  spec.slice = slice;
  spec.threads = threads;
  return batch_shard_csv(run_batch(builtin_plugins(), spec), batch_fingerprint(spec), false);
}

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

}  // namespace

TEST_CASE("batch shards: K/N is 1-based, and anything else is refused with one line",
          "[batch][shard][bad-input]") {
  CHECK(parse_shard("1/3") == BatchSlice{0, 3});
  CHECK(parse_shard("3/3") == BatchSlice{2, 3});
  CHECK(parse_shard("1/1") == BatchSlice{0, 1});
  for (const std::string bad : {"0/3", "4/3", "1/0", "3", "a/3", "1/b", "-1/3", "1/3/3", "", "/"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_shard(bad), Catch::StartsWith("shard '" + bad + "': "));
  }
  CHECK_THROWS_WITH(parse_shard("4/3"), Catch::Contains("K counts from 1 to N"));
  // The slices of 10 runs: round-robin, disjoint, all of them.
  const BatchSlice second{1, 3};
  CHECK(second.count(10) == 3);
  CHECK(second.index(2) == 7);
  CHECK(BatchSlice{0, 3}.count(10) == 4);
  CHECK(second.part(1, 2) == BatchSlice{4, 6});  // rank 1 of 2 within shard 2/3: runs 4 and 10…
}

TEST_CASE("batch shards: 1/3, 2/3, 3/3 merged are the one-process CSV, byte for byte",
          "[batch][shard]") {
  const BatchSpec spec = small_batch();
  const std::string whole = batch_csv(run_batch(builtin_plugins(), spec));
  REQUIRE(lines(whole) == 11);
  // Given in any order, on any threads.
  const std::vector<ShardFile> files = {{"c", shard_file(spec, {2, 3}, 2)},
                                        {"a", shard_file(spec, {0, 3})},
                                        {"b", shard_file(spec, {1, 3}, 2)}};
  CHECK_THAT(files[1].text, Catch::StartsWith("# tvsolve batch shard 1/3 of 10 runs, batch " +
                                              batch_fingerprint(spec) + "\nindex,seed,theta,"));
  const MergedBatch merged = merge_batch_shards(files);
  CHECK(merged.csv == whole);
  CHECK(merged.shards == 3);
  // The summary's statistics, from the rows read back, are the one-process run's exactly.
  const BatchStatistics one = statistics(run_batch(builtin_plugins(), spec));
  CHECK(merged.statistics.runs == 10);
  CHECK(merged.statistics.completed == one.completed);
  CHECK(merged.statistics.mean == one.mean);
  CHECK(merged.statistics.max == one.max);
  // Two shards of a rank's share: a slice of a slice is a slice again.
  BatchSpec half = spec;
  half.slice = BatchSlice{0, 2}.part(1, 2);  // runs 2, 6 of shard 1/2
  const BatchResult part = run_batch(builtin_plugins(), half);
  REQUIRE(part.runs.size() == 2);
  CHECK(part.runs[1].index == 6);
  CHECK(merge_batch_shards({{"one", shard_file(spec, {0, 1})}}).csv == whole);
}

TEST_CASE("batch shards: what does not make one batch is refused, naming the files",
          "[batch][shard][bad-input]") {
  const BatchSpec spec = small_batch();
  const std::string a = shard_file(spec, {0, 3}), b = shard_file(spec, {1, 3}),
                    c = shard_file(spec, {2, 3});
  const auto refused = [](const std::vector<ShardFile>& files) {
    try {
      merge_batch_shards(files);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("not refused");
  };
  CHECK_THAT(refused({{"a", a}, {"b", b}, {"a2", a}, {"c", c}}),
             Catch::StartsWith("a and a2 are both shard 1/3"));
  CHECK_THAT(refused({{"a", a}, {"c", c}}), Catch::StartsWith("shard 2/3 is missing (2 of 3"));
  BatchSpec other = spec;
  other.base.seed = 6;
  CHECK_THAT(refused({{"a", a}, {"b", shard_file(other, {1, 3})}, {"c", c}}),
             Catch::StartsWith("b and a are shards of different batches (batch "));
  CHECK_THAT(refused({{"a", a}, {"b", b}, {"c", shard_file(spec, {2, 4})}}),
             Catch::StartsWith("c and a cut the batch differently (shard 3/4 vs 1/3)"));
  CHECK_THAT(refused({{"whole", batch_csv(run_batch(builtin_plugins(), spec))}}),
             Catch::StartsWith("whole: not a shard of a batch"));
  // An edited or cut file: a row gone, a row moved, the end of a line lost.
  const std::string header = b.substr(0, b.find('\n', b.find('\n') + 1) + 1);
  const std::string rows = b.substr(header.size());
  const std::string first_row = rows.substr(0, rows.find('\n') + 1);
  CHECK_THAT(refused({{"a", a}, {"b", header + rows.substr(first_row.size())}, {"c", c}}),
             Catch::StartsWith("b: 2 rows where shard 2/3 of 10 runs has 3"));
  CHECK_THAT(refused({{"a", a}, {"b", header + rows.substr(first_row.size()) + first_row},
                      {"c", c}}),
             Catch::StartsWith("b, line 3: shard 2/3 has run 1 there, not '4'"));
  CHECK_THAT(refused({{"a", a}, {"b", b.substr(0, b.size() - 1)}, {"c", c}}),
             Catch::Contains("its last line has no end"));
  // A hostile count in the first line allocates nothing by it: refused as missing shards.
  CHECK_THAT(refused({{"x", "# tvsolve batch shard 1/1000000000 of 1000000000 runs, batch "
                            "0123456789abcdef\nindex,seed,status,mssre\n"}}),
             Catch::StartsWith("999999999 shards are missing: 2/1000000000, 3/1000000000"));
  CHECK_THAT(refused({{"x", "# tvsolve batch shard 1/3 of 99999999999 runs, batch "
                            "0123456789abcdef\nindex,seed,status,mssre\n"}}),
             Catch::StartsWith("x: not a shard of a batch"));
  for (const std::string& line : {refused({{"a", a}, {"c", c}}), refused({{"x", "hello\n"}})})
    CHECK(line.find('\n') == std::string::npos);
}

TEST_CASE("tvsolve batch --shard and batch-merge: the one-process CSV, and refusals with exit 2",
          "[batch][shard][cli]") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "tvsolve_test_batch_shards";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string batch =
      "batch --problem random-smooth --set m=3 --set n=5 --noise gaussian:0,1 --tf 1 --runs 4 "
      "--grid theta=0.2,0.4 --noise.seed 3 --out ";
  const auto path = [&](const std::string& name) { return (dir / name).string(); };
  const auto whole = tvsolve_test::run_cli(batch + path("whole.csv") + " --threads 2");
  REQUIRE(whole.code == 0);
  for (int k = 1; k <= 3; ++k) {
    const auto shard = tvsolve_test::run_cli(batch + path("s" + std::to_string(k) + ".csv") +
                                             " --threads 1 --shard " + std::to_string(k) + "/3");
    INFO(shard.text);
    REQUIRE(shard.code == 0);
    CHECK_THAT(shard.text, Catch::StartsWith("tvsolve batch: shard " + std::to_string(k) +
                                             "/3, " + (k < 3 ? "3" : "2") + " of 8 runs on 1 thread"));
  }
  const auto merge = tvsolve_test::run_cli("batch-merge " + path("s3.csv") + " " + path("s1.csv") +
                                           " " + path("s2.csv") + " --out " + path("merged.csv"));
  INFO(merge.text);
  REQUIRE(merge.code == 0);
  CHECK_THAT(merge.text, Catch::StartsWith("tvsolve batch-merge: 3 shards, 8 runs, written to "));
  // The same MSSRE line as the one-process summary's.
  const std::string mssre = whole.text.substr(whole.text.find("  MSSRE"));
  CHECK(merge.text.find(mssre.substr(0, mssre.find('\n'))) != std::string::npos);
  CHECK(read(path("merged.csv")) == read(path("whole.csv")));

  const auto refused = [&](const std::string& args, const std::string& expected) {
    const auto r = tvsolve_test::run_cli(args);
    INFO(args << "\n" << r.text);
    CHECK(r.code == 2);
    CHECK(lines(r.text) == 1);
    CHECK_THAT(r.text, Catch::StartsWith("tvsolve: error: ") && Catch::Contains(expected));
  };
  const std::string s1 = path("s1.csv"), s2 = path("s2.csv"), s3 = path("s3.csv");
  refused("batch-merge " + s1 + " " + s2 + " " + s2 + " " + s3 + " --out " + path("m.csv"),
          "are both shard 2/3");
  refused("batch-merge " + s1 + " " + s3 + " --out " + path("m.csv"), "shard 2/3 is missing");
  std::string foreign = batch;  // another noise seed: another batch
  foreign.replace(foreign.find("--noise.seed 3"), 14, "--noise.seed 9");
  REQUIRE(tvsolve_test::run_cli(foreign + path("foreign.csv") + " --shard 2/3").code == 0);
  refused("batch-merge " + s1 + " " + path("foreign.csv") + " " + s3 + " --out " + path("m.csv"),
          "are shards of different batches");
  refused("batch-merge " + s1 + " " + s2 + " " + s3 + " --out " + s1, "shard file");
  refused(batch + path("x.csv") + " --shard 4/3", "shard '4/3': K counts from 1 to N");
  refused(batch + path("x.csv") + " --shard 0/3", "shard '0/3': K counts from 1 to N");
  refused(batch + path("x.csv") + " --shard two/3", "shard 'two/3': ");
  refused(batch + path("x.csv") + " --shard 3", "expected K/N");
  refused("batch --tf 1 --shard 1/2", "--shard needs --out");
  CHECK_FALSE(std::filesystem::exists(path("m.csv")));
  CHECK_FALSE(std::filesystem::exists(path("x.csv")));
  std::filesystem::remove_all(dir);
}
