// No output file holds NaN or inf (studio/common/finite.h): an overflow is an error
// naming the increment and the element; a column with no value is empty, not `nan`.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/cli_util.h"
#include "common/csv.h"
#include "common/finite.h"

using namespace clitest;
using namespace oristudio::studio;
using Catch::Matchers::Contains;

namespace {

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// Every data cell of every CSV below `dir` is empty, a finite number or a word (never nan, inf).
void check_no_nonfinite(const fs::path& dir) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".csv") {
      ++files;
      const auto rows = read_csv(e.path());
      for (size_t r = 1; r < rows.size(); ++r)
        for (const auto& c : rows[r]) {
          INFO(e.path().string() << " row " << r << ": '" << c << "'");
          char* end = nullptr;
          const double v = std::strtod(c.c_str(), &end);
          if (!c.empty() && end == c.c_str() + c.size()) CHECK(std::isfinite(v));
          CHECK_FALSE(std::regex_search(c, std::regex("^-?(nan|inf)", std::regex::icase)));
        }
    } else if (ext == ".vtu") {
      ++files;
      const std::string text = slurp(e.path());
      CHECK_FALSE(std::regex_search(text, std::regex("(^|[ >])-?(nan|inf)([ <]|$)", std::regex::icase)));
    }
  }
  CHECK(files > 0);
}

int column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  REQUIRE(it != header.end());
  return static_cast<int>(it - header.begin());
}

const std::vector<std::string> kNoImages = {"--set", "output.png=false", "--set", "output.plots=false", "-q"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b = kNoImages) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("non-finite: bar k = 1e308 is an error naming the increment and the element", "[cli][nonfinite]") {
  const fs::path dir = scratch("overflow-k");
  const fs::path out = dir / "out";
  // Was: min_eigenvalue = inf from increment 18 on, stable = 1, exit 0.
  const Child c = spawn(with({"run", workflow("one-crease.yaml").string(), "-o", out.string(), "--unset", "design",
                              "--set", "materials.bar.k=1e308"}),
                        dir);
  CHECK(wait_for(c) == 3);
  const std::string err = c.err();
  INFO(err);
  std::smatch m;
  REQUIRE(std::regex_search(err, m,
                            std::regex("a number overflowed at increment ([0-9]+) \\(load factor [^)]*\\): "
                                       "min_eigenvalue is infinite")));
  const int increment = std::stoi(m[1]);
  CHECK_THAT(err, Contains("the tangent stiffness is beyond double precision") && Contains("bar 0 (nodes 0-1"));
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  CHECK(summary["status"] == "failed");
  CHECK(summary["exit_code"] == 3);
  // The states before the overflow are kept, as finite numbers.
  CHECK(read_csv(out / "profile_initial.csv").size() == static_cast<size_t>(1 + increment));
  check_no_nonfinite(out);
}

TEST_CASE("non-finite: a derivative-free optimizer leaves first_order_optimality empty", "[cli][nonfinite]") {
  const fs::path dir = scratch("gn-direct");
  const fs::path out = dir / "out";
  // Was: nan in every row of history.csv.
  const int rc = run(with({"run", workflow("one-crease.yaml").string(), "-o", out.string(), "--set",
                           "optimizer.algorithm=GN_DIRECT", "--set", "optimizer.max_evaluations=30"}),
                     dir);
  CHECK((rc == 0 || rc == 3));  // GN_DIRECT may stop on its budget
  const auto rows = read_csv(out / "history.csv");
  REQUIRE(rows.size() > 2);
  const int opt = column(rows[0], "first_order_optimality");
  for (size_t r = 1; r < rows.size(); ++r) CHECK(rows[r][opt].empty());
  check_no_nonfinite(out);
}

TEST_CASE("non-finite: without stability labels min_eigenvalue is empty", "[cli][nonfinite]") {
  const fs::path dir = scratch("no-eigenvalues");
  const fs::path out = dir / "out";
  REQUIRE(run(with({"run", workflow("one-crease.yaml").string(), "-o", out.string(), "--unset", "design", "--set",
                    "analysis.stability=false", "--set", "output.vtu=false"}),
              dir) == 0);
  const auto rows = read_csv(out / "profile_initial.csv");
  const int ev = column(rows[0], "min_eigenvalue");
  REQUIRE(rows.size() > 2);
  for (size_t r = 1; r < rows.size(); ++r) {
    REQUIRE(static_cast<int>(rows[r].size()) == static_cast<int>(rows[0].size()));
    CHECK(rows[r][ev].empty());
  }
  check_no_nonfinite(out);
}

TEST_CASE("non-finite: the writers refuse a non-finite number, naming where it is", "[nonfinite]") {
  CsvTable t({"step", "energy"});
  t.add({1.0, 2.5});
  t.add({2.0, Cell()});  // no value: an empty cell
  CHECK(t.str() == "step,energy\n1,2.5\n2,\n");
  CHECK_THROWS_WITH(t.add({3.0, HUGE_VAL}), Contains("column energy, row 3") && Contains("inf"));
  CHECK_THROWS_WITH(t.add({std::nan(""), 1.0}), Contains("column step, row 3") && Contains("NaN"));
  nlohmann::json j = {{"a", 1.0}, {"b", {{"c", std::nan("")}}}, {"d", {1.0, HUGE_VAL}}};
  CHECK(null_nonfinite(j) == std::vector<std::string>{"b.c", "d.1"});
  CHECK(j["b"]["c"].is_null());
  CHECK(j["d"][1].is_null());
  CHECK(j["d"][0] == 1.0);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2, 3);
  require_finite(m, "frame 0");
  m(1, 2) = -HUGE_VAL;
  CHECK_THROWS_WITH(require_finite(m, "frame 0, point data 'displacement'"),
                    Contains("frame 0, point data 'displacement': row 1, column 2"));
}
