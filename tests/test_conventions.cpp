// The conventions table (experiments/conventions.hpp): which variants change a verdict, under
// which a claim is confirmed, and the report's section.
#include "tvsolve/experiments/conventions.hpp"

#include <catch2/catch.hpp>

using namespace tvsolve::experiments;

namespace {

Claim claim(const std::string& key, Verdict verdict, double number,
            const std::string& source = "") {
  Claim c;
  c.key = key;
  c.paper = "the paper's " + key;
  c.verdict = verdict;
  c.numbers = {{"error", number}};
  c.source = source;
  return c;
}

}  // namespace

TEST_CASE("conventions table: the columns that change a verdict and where a claim holds",
          "[conventions]") {
  const std::vector<Claim> defaults = {claim("a", Verdict::NotConfirmed, 1.5),
                                       claim("b", Verdict::Confirmed, 2.0),
                                       claim("base", Verdict::Confirmed, 3.0, "baseline")};
  // "raw" confirms a, "squared" changes nothing, "eta" loses b and does not assess a.
  const ConventionsTable t = conventions_table(
      "as above", defaults, {"raw", "squared", "eta"}, {"injection raw", "squared", "η = 1"},
      {{claim("a", Verdict::Confirmed, 0.25), claim("b", Verdict::Confirmed, 2.5)},
       {claim("a", Verdict::NotConfirmed, 1.25), claim("b", Verdict::Confirmed, 2.0)},
       {claim("b", Verdict::Partly, 4.0)}});
  REQUIRE(t.rows.size() == 2);  // the baseline's claim is not the paper's
  CHECK(t.keys == std::vector<std::string>{"default", "raw", "squared", "eta"});
  CHECK(t.changing() == std::vector<std::size_t>{1, 3});
  CHECK(t.confirmed_under(0) == std::vector<std::string>{"raw"});
  CHECK(t.confirmed_under(1) == std::vector<std::string>{"default", "raw", "squared"});
  CHECK(t.cell("a", "raw").figure == "error 0.25");
  CHECK(t.cell("a", "eta").figure == "not assessed");
  CHECK(t.cell("a", "eta").verdict == Verdict::NotConfirmed);
  CHECK(t.cell("b", "eta").verdict == Verdict::Partly);
  CHECK_THROWS_WITH(t.cell("c", "raw"), Catch::Contains("no claim 'c'"));
  CHECK_THROWS_WITH(t.cell("a", "cubed"), Catch::Contains("no variant 'cubed'"));

  const std::string md = conventions_markdown(t);
  CHECK_THAT(md, Catch::Contains("| claim | `default`: as above | `raw`: injection raw | `eta`: η = 1 | "
                                 "confirmed under |"));
  CHECK_THAT(md, Catch::Contains("Changing no verdict, not shown: `squared` (squared)"));
  CHECK_THAT(md, Catch::Contains("| the paper's a (`a`) | error 1.5: **not confirmed** | error 0.25: "
                                 "confirmed | not assessed: **not confirmed** | `raw` |"));
  CHECK_THAT(md, Catch::Contains("| the paper's b (`b`) | error 2: confirmed | error 2.5: confirmed | "
                                 "error 4: **partly** | `default`, `raw` and `squared` |"));
  // a claim no variant confirms says so
  const ConventionsTable none =
      conventions_table("as above", {claim("a", Verdict::Partly, 1.0)}, {"raw"}, {"raw"},
                        {{claim("a", Verdict::NotConfirmed, 2.0)}});
  CHECK_THAT(conventions_markdown(none), Catch::EndsWith("| none |\n"));
  CHECK_THROWS_AS(conventions_table("x", defaults, {"raw"}, {}, {{}}), std::invalid_argument);
}
