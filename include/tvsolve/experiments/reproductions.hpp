// The reproductions of the seed papers by name: what `tvsolve reproduce NAME`, Python's
// tvsolve.reproduce(name) and the tests iterate, so that a new reproduction is one entry here,
// not a command, a binding and a test wired by hand. Each entry declares the settings a user
// may change (a Schema: its flags, keywords and checks), runs compute → assess → render, and
// gives its runs as data (ReproductionData) for Python and the tests.
#pragma once

#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/experiments/conventions.hpp"
#include "tvsolve/experiments/progress.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/report/report.hpp"
#include "tvsolve/simulate.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tvsolve::experiments {

// One run of a reproduction as data: the texts and numbers that say which run it is (level,
// method, noise …), what was measured of it (max_error …), its summary and its trace.
struct RunRecord {
  std::vector<std::pair<std::string, std::string>> texts;
  std::vector<std::pair<std::string, double>> numbers;
  Summary summary;
  std::vector<Sample> trace;

  // The text or number of that key; throws std::out_of_range naming it when there is none.
  const std::string& text(const std::string& key) const;
  double number(const std::string& key) const;
};

// What a reproduction computed, as data: its runs (under `runs_key`, "runs" or Table I's
// "cells") and its further results under dotted keys ("omega_star.position.constant"), which
// Python nests into dicts. Every surface that gives a reproduction's data reads it from here.
struct ReproductionData {
  std::string runs_key = "runs";
  std::vector<RunRecord> runs;
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, std::vector<double>>> series;
  std::vector<std::pair<std::string, std::string>> texts;

  // The run whose texts and numbers include every pair given (numbers compared exactly);
  // throws std::out_of_range when none or several match.
  const RunRecord& run(const std::vector<std::pair<std::string, std::string>>& texts,
                       const std::vector<std::pair<std::string, double>>& numbers = {}) const;
  double number(const std::string& key) const;  // throws std::out_of_range naming it
};

// What one reproduction produced.
struct ReproductionOutcome {
  report::Report report;
  std::vector<Claim> claims;
  ReproductionData data;
  // The status a program exits with: the first run that failed where a failed run is an error
  // (Table I); Completed where failed runs are results of the experiment (the tracking tasks).
  RunStatus status = RunStatus::Completed;
  // The paper's claims under each open convention (empty when the `conventions` setting is off).
  ConventionsTable conventions;
};

struct Reproduction {
  std::string name;         // "table1", "puma560", …
  std::string description;  // one line, for --help and `tvsolve list`
  std::string out;          // the default report folder
  Schema settings;          // backend, seed, methods, and the reproduction's own (table1's gain)
  std::function<ReproductionOutcome(const Plugins&, const Settings&, const Progress&)> run;
};

// In the order `tvsolve reproduce --help` lists them.
const std::vector<Reproduction>& reproductions();
// Throws std::invalid_argument naming the nearest known name.
const Reproduction& find_reproduction(const std::string& name);
// `name` with `settings` (checked against its schema first): compute, assess, render.
ReproductionOutcome reproduce(const Plugins& plugins, const std::string& name,
                              const Config& settings = {}, const Progress& progress = {});

}  // namespace tvsolve::experiments
