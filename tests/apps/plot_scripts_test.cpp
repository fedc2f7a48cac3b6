// Tests of apps/gnuplot.cpp and apps/plot_scripts.cpp: input text (a preset's name, a title)
// reaches a gnuplot script only as data, whatever its bytes. A hostile corpus goes into every
// script; the script's code must be that of a harmless text, and gnuplot itself must draw it
// without running anything.
#include "cac/apps/plot_scripts.h"
#include "cac/apps/gnuplot.h"

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/subprocess.h"
#include "gnuplot_lexer.h"

namespace cac::app {
namespace {

namespace fs = std::filesystem;

// A file a successful injection would create.
fs::path canary() {
  return fs::temp_directory_path() / ("cac_plot_canary_" + std::to_string(::getpid()));
}

// Text that would run a command, end the command, or break the literal, if it reached the script
// as code; and bytes a literal cannot hold.
std::vector<std::string> hostile_corpus() {
  const std::string touch = "touch " + canary().string();
  std::vector<std::string> c = {
      // The issue's preset name: ends the title, runs system(), reopens a title.
      "x'\nsystem('" + touch + "')\nset title 'y",
      "x'; system('" + touch + "'); set title 'y",
      "'.system('" + touch + "').'",
      "x\" . system(\"" + touch + "\") . \"",
      "`" + touch + "`",
      "x'`" + touch + "`'",
      "$(" + touch + ")",
      "@macro @x",
      "\\",
      "ends in a backslash\\",
      "back\\slash\\'quote",
      "''''",
      "'",
      "\"",
      "\r\nsystem('" + touch + "')",
      std::string("nul\0byte'\0", 10),
      "\x1b[2J\x1b]0;title\x07",
      "EOD",
      "\nEOD\nsystem('" + touch + "')\n",
      "# comment ' \"",
      "{/Symbol a}_^&~@",
      "\xff\xfe invalid \xc3",
      "unicode \xc2\xb1 \xe2\x89\xa5",
      std::string(100000, '\''),
      std::string(5000, 'x') + "'\nsystem('" + touch + "')\n",
      "",
  };
  return c;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// Harmless text shown as long as `text` (a plot's layout follows its labels' length): what the
// script's code must not differ from.
std::string harmless(const std::string& text) {
  return std::string(gnuplot_text(text).size() - 2, 'x');
}

tasks::SweepPlan plan_of(const std::vector<std::string>& algos, std::vector<double> dts) {
  tasks::SweepPlan plan;
  plan.algos = algos;
  plan.dts = std::move(dts);
  plan.trials = 2;
  plan.max_epochs = 10;
  return plan;
}

tasks::SweepResults results_of(const tasks::SweepPlan& plan) {
  tasks::SweepResults r(plan.tasks());
  for (std::size_t i = 0; i < r.size(); ++i) {
    tasks::TrialRecord t;
    const bool ok = i % 3 != 0;
    t.outcome = ok ? tasks::TrialOutcome::Success : tasks::TrialOutcome::Stuck;
    t.epochs = ok ? static_cast<int>(3 + i % 5) : plan.max_epochs;
    if (ok) t.epochs_to_success = t.epochs;
    t.steps = 100;
    r[i] = t;
  }
  return r;
}

const char* const kEpochsCsv =
    "epoch,steps,balanced_s,outcome,return,failure\n1,20,0.2,fail,-1,angle\n2,40,0.4,fail,-1,"
    "angle\n3,1000,10,success,0,none\n";
const char* const kValueMapCsv =
    "theta,theta_dot,value,action\n-3,-1,0.1,1\n0,-1,0.2,-1\n3,-1,0.3,1\n-3,1,0.1,1\n0,1,0.2,"
    "-1\n3,1,0.3,1\n";

// Every script the suite draws, with `text` wherever input text goes.
std::vector<std::string> scripts_with(const std::string& text) {
  std::vector<std::string> s;
  s.push_back(learning_curve_script(kEpochsCsv, text, 10.0, 3));
  s.push_back(value_map_script(kValueMapCsv, text));
  for (const std::vector<double>& dts : {std::vector<double>{0.02, 0.01}, {0.02}}) {
    const tasks::SweepPlan plan = plan_of({text, text + "2", "cac"}, dts);
    s.push_back(fig2_script(plan, results_of(plan)));
  }
  return s;
}

TEST(GnuplotText, IsOneSingleQuotedLiteralOfPrintableText) {
  for (const std::string& text : hostile_corpus()) {
    const std::string lit = gnuplot_text(text);
    const test::GnuplotScan scan = test::scan_gnuplot("set title " + lit + "\n");
    ASSERT_EQ(scan.singles.size(), 1U) << lit;
    EXPECT_FALSE(scan.open_literal) << lit;
    EXPECT_FALSE(scan.control_bytes) << lit;
    EXPECT_EQ(scan.code, "set title ''\n") << lit;
    EXPECT_LE(scan.singles[0].size(), kPlotTextChars);
  }
  EXPECT_EQ(gnuplot_text("cac-rbf-ct"), "'cac-rbf-ct'");
  EXPECT_EQ(gnuplot_text("it's"), "'it\\x27s'");
  EXPECT_EQ(gnuplot_text("'''x'"), "'\\x27\\x27\\x27x\\x27'");
  EXPECT_EQ(gnuplot_text("a\nb"), "'a\\x0ab'");
}

TEST(GnuplotDatablock, HoldsOnlyDataLines) {
  const std::string block = gnuplot_datablock("d", "1,2\nEOD\n'x'\n`id`\n3,4");
  EXPECT_EQ(block, "$d << EOD\n1,2\n#EOD\n?x?\n?id?\n3,4\nEOD\n");
}

TEST(PlotScripts, InputTextChangesNoCodeOfAnyScript) {
  for (const std::string& text : hostile_corpus()) {
    const std::vector<std::string> bad = scripts_with(text);
    const std::vector<std::string> good = scripts_with(harmless(text));
    ASSERT_EQ(bad.size(), good.size());
    for (std::size_t i = 0; i < bad.size(); ++i) {
      const test::GnuplotScan b = test::scan_gnuplot(bad[i]);
      EXPECT_EQ(b.code, test::scan_gnuplot(good[i]).code) << "script " << i << ": " << bad[i];
      EXPECT_FALSE(b.open_literal) << bad[i];
      EXPECT_FALSE(b.control_bytes) << bad[i];
      // No path and no placeholder: the plot goes to gnuplot's stdout.
      EXPECT_NE(bad[i].find("set output\n"), std::string::npos);
    }
  }
}

TEST(PlotScripts, GnuplotDrawsEveryHostileTextAndRunsNothing) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path dir = fs::temp_directory_path() / ("cac_plot_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::remove(canary());
  int drawn = 0;
  for (const std::string& text : hostile_corpus()) {
    for (const std::string& script : scripts_with(text)) {
      // gnuplot's own verdict: a clean parse (exit 0, no warning) and a whole PNG.
      Subprocess g({"gnuplot", "/dev/stdin"}, Subprocess::Stdin::Pipe, Subprocess::Stdout::Capture);
      g.write_stdin(script.data(), script.size());
      const ProcessExit e = g.wait();
      EXPECT_TRUE(e.ok()) << e.reason << "\n" << script.substr(0, 2000);
      // Only layout warnings (a long label leaves little room), never a parse error.
      for (const std::string& line : lines_of(e.stderr_tail)) {
        if (line.rfind("\"/dev/stdin\" line ", 0) == 0) {
          EXPECT_NE(line.find(": warning: "), std::string::npos) << line;
        }
      }
      EXPECT_GT(e.stdout_data.size(), 1000U);
      EXPECT_FALSE(fs::exists(canary())) << "gnuplot ran a command of: " << script.substr(0, 2000);
      ++drawn;
    }
  }
  // And through run_gnuplot into a file.
  EXPECT_EQ(run_gnuplot(scripts_with(hostile_corpus()[0])[0], dir / "curve.png"), "");
  EXPECT_GT(fs::file_size(dir / "curve.png"), 1000U);
  EXPECT_EQ(drawn, static_cast<int>(hostile_corpus().size() * 4));
  fs::remove_all(dir);
  fs::remove(canary());
}

TEST(RunGnuplot, AScriptErrorIsAWarningAndWritesNothing) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path png = fs::temp_directory_path() / ("cac_plot_bad_" + std::to_string(::getpid()));
  // gnuplot stops at the first error: the line after it never runs.
  const std::string why =
      run_gnuplot("set terminal pngcairo\nset output\nset nonsense\nplot x\n", png);
  EXPECT_NE(why.find("gnuplot failed to draw"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(png));
  // No plot drawn at all (exit 0, empty stdout): a warning, nothing written.
  EXPECT_NE(run_gnuplot("print 1\n", png).find("no complete PNG"), std::string::npos);
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace cac::app
