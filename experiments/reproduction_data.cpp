// Each reproduction's results as data (ReproductionData): one record per run, with what names
// the run and what was measured of it, and the further results under dotted keys. The registry
// (reproductions.cpp) fills the outcome's data from here, so that Python and the tests read
// every reproduction the same way instead of walking each one's result arrays.
#include "reproduction_data.hpp"

#include "tvsolve/experiments/baseline.hpp"

#include <stdexcept>

namespace tvsolve::experiments {

const std::string& RunRecord::text(const std::string& key) const {
  for (const auto& [k, v] : texts)
    if (k == key) return v;
  throw std::out_of_range("the run has no text '" + key + "'");
}

double RunRecord::number(const std::string& key) const {
  for (const auto& [k, v] : numbers)
    if (k == key) return v;
  throw std::out_of_range("the run has no number '" + key + "'");
}

const RunRecord& ReproductionData::run(
    const std::vector<std::pair<std::string, std::string>>& want_texts,
    const std::vector<std::pair<std::string, double>>& want_numbers) const {
  const RunRecord* found = nullptr;
  int matches = 0;
  for (const RunRecord& r : runs) {
    bool all = true;
    for (const auto& [k, v] : want_texts) {
      bool has = false;
      for (const auto& [rk, rv] : r.texts) has = has || (rk == k && rv == v);
      all = all && has;
    }
    for (const auto& [k, v] : want_numbers) {
      bool has = false;
      for (const auto& [rk, rv] : r.numbers) has = has || (rk == k && rv == v);
      all = all && has;
    }
    if (all) found = &r, ++matches;
  }
  if (matches != 1)
    throw std::out_of_range(std::to_string(matches) + " runs match where one should");
  return *found;
}

double ReproductionData::number(const std::string& key) const {
  for (const auto& [k, v] : numbers)
    if (k == key) return v;
  throw std::out_of_range("the reproduction has no number '" + key + "'");
}

namespace {

// A tracking run's record: its measures over [0, duration) and its trace, moved out.
RunRecord tracking_record(TrackingRun& run, double duration) {
  RunRecord r;
  r.numbers = {{"max_error", max_error(run, 0.0, duration)},
               {"peak_rate", run.peak_rate},
               {"iterations_per_update", iterations_per_update(run.summary)}};
  r.summary = run.summary;
  r.trace = std::move(run.trace);
  return r;
}

}  // namespace

ReproductionData data_of(Table1Results&& results) {
  const Table1Options& o = results.options;
  ReproductionData data;
  data.runs_key = "cells";
  for (std::size_t d = 0; d < o.dts.size(); ++d)
    for (std::size_t s = 0; s < o.methods.size(); ++s)
      for (std::size_t w = 0; w < o.noises.size(); ++w) {
        Table1Cell& c = results.cells[d][s][w];
        RunRecord r;
        r.texts = {{"label", o.methods[s].label},
                   {"stepper", o.methods[s].stepper},
                   {"noise", o.noises[w].key}};
        r.numbers = {{"dt", o.dts[d]},
                     {"mssre_steady", c.mssre(o.steady_state)},
                     {"mssre_well_conditioned", c.mssre(o.well_conditioned)},
                     {"own_equation", c.solved_residual(o.well_conditioned)},
                     {"paper_mssre", table1_paper_mssre(o.methods[s].label, o.dts[d], o.noises[w].key)},
                     {"iterations_per_update", iterations_per_update(c.summary)}};
        r.summary = c.summary;
        r.trace = std::move(c.trace);
        data.runs.push_back(std::move(r));
      }
  return data;
}

ReproductionData data_of(Puma560Results&& results) {
  const Puma560Options& o = results.options;
  ReproductionData data;
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (std::size_t n = 0; n < o.noises.size(); ++n) {
        RunRecord r = tracking_record(results.runs[f][m][n], o.duration);
        r.texts = {{"level", key_of(kPumaLevels[f])},
                   {"label", o.methods[m].label},
                   {"stepper", o.methods[m].stepper},
                   {"noise", o.noises[n].key}};
        data.runs.push_back(std::move(r));
      }
  // The sweep of MNI's error over the noise scale, and ω* where it crosses the task's bound.
  data.series.emplace_back("sweep.scales", o.scales);
  for (int f = 0; f < 2; ++f) {
    const std::string level = key_of(kPumaLevels[f]);
    std::size_t i = 0;
    for (const PumaNoise& n : o.noises) {
      if (n.key == "zero") continue;
      data.series.emplace_back("sweep." + level + "." + n.key, results.sweep[f][i]);
      data.numbers.emplace_back("omega_star." + level + "." + n.key, results.omega_star[f][i]);
      ++i;
    }
  }
  return data;
}

ReproductionData data_of(PandaCloverResults&& results) {
  const PandaCloverOptions& o = results.options;
  const Level levels[] = {Level::Position, Level::Velocity};
  ReproductionData data;
  for (int f = 0; f < 2; ++f)
    for (std::size_t m = 0; m < o.methods.size(); ++m)
      for (int n = 0; n < 2; ++n) {
        RunRecord r = tracking_record(results.runs[f][m][n], o.duration);
        r.texts = {{"level", key_of(levels[f])},
                   {"label", o.methods[m].label},
                   {"stepper", o.methods[m].stepper},
                   {"noise", kPandaNoiseKeys[n]}};
        data.runs.push_back(std::move(r));
      }
  data.texts.emplace_back("ramp", results.ramp);
  return data;
}

ReproductionData data_of(SerialButterflyResults&& results) {
  const SerialButterflyOptions& o = results.options;
  ReproductionData data;
  for (std::size_t c = 0; c < results.runs.size(); ++c)
    for (std::size_t m = 0; m < o.methods.size(); ++m) {
      TrackingRun& run = results.runs[c][m];
      const double steady = max_error(run, o.settled, o.duration);
      RunRecord r = tracking_record(run, o.duration);
      r.texts = {{"condition", kButterflyConditions[c].key},
                 {"label", o.methods[m].label},
                 {"stepper", o.methods[m].stepper}};
      r.numbers.emplace_back("steady_state_error", steady);
      data.runs.push_back(std::move(r));
    }
  return data;
}

ReproductionData data_of(StewartResults&& results) {
  const StewartOptions& o = results.options;
  ReproductionData data;
  for (std::size_t e = 0; e < o.experiments.size(); ++e)
    for (std::size_t g = 0; g < o.experiments[e].gaps.size(); ++g)
      for (std::size_t i = 0; i < std::size(kStewartInjections); ++i)
        for (std::size_t m = 0; m < o.methods.size(); ++m) {
          TrackingRun& run = results.runs[e][g][i][m];
          const double steady = max_error(run, o.settled, o.duration);
          RunRecord r = tracking_record(run, o.duration);
          r.texts = {{"experiment", o.experiments[e].key},
                     {"injection", kStewartInjectionKeys[i]},
                     {"label", o.methods[m].label},
                     {"stepper", o.methods[m].stepper}};
          r.numbers.emplace_back("l", o.experiments[e].gaps[g]);
          r.numbers.emplace_back("steady_state_error", steady);
          data.runs.push_back(std::move(r));
        }
  return data;
}

ReproductionData data_of(ZooResults&& results) {
  const ZooOptions& o = results.options;
  ReproductionData data;
  const auto record = [&](ZooCell& c, std::size_t p, std::size_t s, double dt,
                          const std::string& noise, const char* part) {
    RunRecord r;
    r.texts = {{"part", part},
               {"problem", o.problems[p].key},
               {"label", o.methods[s].label},
               {"stepper", o.methods[s].stepper},
               {"noise", noise}};
    r.numbers = {{"dt", dt}, {"mssre", c.summary.mssre}, {"end_t", c.end_t},
                 {"end_lambda", c.end_lambda}};
    r.summary = c.summary;
    r.trace = std::move(c.trace);
    data.runs.push_back(std::move(r));
  };
  for (std::size_t p = 0; p < o.problems.size(); ++p)
    for (std::size_t s = 0; s < o.methods.size(); ++s) {
      for (std::size_t d = 0; d < o.dts.size(); ++d)
        for (std::size_t w = 0; w < o.noises.size(); ++w)
          record(results.cells[p][d][s][w], p, s, o.dts[d], o.noises[w].key, "cell");
      for (std::size_t l = 0; l < o.ladder.size(); ++l)
        record(results.ladder[p][s][l], p, s, o.ladder[l], "zero", "ladder");
    }
  return data;
}

}  // namespace tvsolve::experiments
