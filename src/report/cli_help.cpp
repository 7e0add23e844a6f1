#include "tvsolve/report/cli_help.hpp"

#include "tvsolve/exit_codes.hpp"

#include <map>

namespace tvsolve::report {

std::vector<std::string> help_examples(const std::string& path) {
  // Small sizes: tests/test_cli_help.cpp runs each of them as shown.
  static const std::map<std::string, std::vector<std::string>> examples = {
      {"",
       {"tvsolve list", "tvsolve run --problem rotation2x2 --stepper zdt --tf 1",
        "tvsolve run --help"}},
      {"run",
       {"tvsolve run --problem paper-linear --stepper mni --noise constant:200 --tf 1",
        "tvsolve run --problem rotation2x2 --backend svd --tf 1 --trace run.csv --json run.json",
        "tvsolve run --problem grid-linear --set n=400 --backend cg --tf 0.1",
        "tvsolve run --tf 1 --dump run.toml", "tvsolve run run.toml --tf 2",
        "tvsolve run --tf 2 --checkpoint run.ckpt --checkpoint-every 50",
        "tvsolve run --resume run.ckpt --json resumed.json"}},
      {"batch",
       {"tvsolve batch --noise uniform:0,2 --runs 8 --tf 1 --out runs.csv",
        "tvsolve batch --grid stepper=mni,zdt --grid dt=0.01,0.005 --tf 1 --out grid.csv",
        "tvsolve batch --runs 4 --tf 1 --shard 1/2 --out shard1.csv"}},
      {"batch-merge",
       {"tvsolve batch --runs 4 --tf 1 --shard 1/2 --out shard1.csv",
        "tvsolve batch --runs 4 --tf 1 --shard 2/2 --out shard2.csv",
        "tvsolve batch-merge shard1.csv shard2.csv --out runs.csv"}},
      {"list", {"tvsolve list"}},
      {"tune",
       {"tvsolve tune --problem rotation2x2 --stepper mni --tf 2 --max-evaluations 20",
        "tvsolve tune --stepper nsn --objective settling --tf 2 --max-evaluations 20"}},
      {"plot",
       {"tvsolve run --stepper mni --tf 1 --trace mni.csv",
        "tvsolve run --stepper zdt --tf 1 --trace zdt.csv",
        "tvsolve plot mni.csv zdt.csv --label MNI --label ZDT --out residuals.png"}},
      {"reproduce", {"tvsolve reproduce puma560 --out out/puma560"}},
      {"study", {"tvsolve study order --problem rotation2x2 --no-plots"}},
      {"study order",
       {"tvsolve study order --problem rotation2x2 --stepper mni --stepper zdt --no-plots",
        "tvsolve study order --problem matrix-inverse --count 5 --out out/order --no-plots"}},
      {"study noise",
       {"tvsolve study noise --problem rotation2x2 --noise-template constant:{} --no-plots",
        "tvsolve study noise --noise-template uniform:0,{} --seeds 2 --count 3 --no-plots"}},
  };
  const auto found = examples.find(path);
  if (found != examples.end()) return found->second;
  if (path.rfind("reproduce ", 0) == 0)  // each reproduction alike
    return {"tvsolve " + path + " --no-plots --out out/" + path.substr(10)};
  return {};
}

std::string help_footer(const std::string& path) {
  std::string text;
  const std::vector<std::string> examples = help_examples(path);
  if (!examples.empty()) text += "Examples:\n";
  for (const std::string& e : examples) text += "  " + e + "\n";
  text += (examples.empty() ? "" : "\n") + std::string("Exit codes:\n");
  for (const ExitCode& c : exit_codes())
    text += (c.code < 10 ? "    " : "  ") + std::to_string(c.code) + "  " + c.meaning + "\n";
  return text;
}

std::string exit_codes_markdown() {
  std::string text = "| exit code | meaning |\n|---|---|\n";
  for (const ExitCode& c : exit_codes())
    text += "| " + std::to_string(c.code) + " | " + c.meaning + " |\n";
  return text;
}

std::string help_type_name(const std::string& name) {
  const std::string last = name.substr(name.find_last_of(':') + 1);  // npos + 1 = 0
  for (const char* machine : {"TEXT", "INT", "UINT", "FLOAT", "UINT64", "INT64", "BOOLEAN",
                              "ENUM", "CHAR"})
    if (last == machine) return "VALUE";
  return last;
}

}  // namespace tvsolve::report
