// Fuzz target: input text on its way into a gnuplot script (a preset's name or path labels
// fig2.png, a title names the learner). The input is that text, put wherever the suite puts
// input text in its scripts (the learning curve's title, the value map's, fig2's legend and tic
// labels over several dts and over one). A finding is a script whose code, its string literals'
// contents removed (tests/apps/gnuplot_lexer.h), differs from the same script with harmless
// text of the same shown length, or that holds an unclosed literal or a control byte: input
// would then be read by gnuplot as code.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../apps/gnuplot_lexer.h"
#include "cac/apps/gnuplot.h"
#include "cac/apps/plot_scripts.h"
#include "fuzz_target.h"

namespace {

const char* const kEpochsCsv =
    "epoch,steps,balanced_s,outcome,return,failure\n1,20,0.2,fail,-1,angle\n2,1000,10,success,0,"
    "none\n";
const char* const kValueMapCsv = "theta,theta_dot,value,action\n-3,-1,0.1,1\n3,1,0.3,-1\n";

std::vector<std::string> scripts_with(const std::string& text) {
  std::vector<std::string> s;
  s.push_back(cac::app::learning_curve_script(kEpochsCsv, text, 10.0, 2));
  s.push_back(cac::app::value_map_script(kValueMapCsv, text));
  for (const std::vector<double>& dts : {std::vector<double>{0.02, 0.01}, {0.02}}) {
    cac::tasks::SweepPlan plan;
    plan.algos = {text, text + "2"};
    plan.dts = dts;
    plan.trials = 1;
    plan.max_epochs = 5;
    cac::tasks::SweepResults results(plan.tasks());
    // One finished trial over several dts (a point and its label); none for one dt, whose
    // chart would bootstrap its intervals (seeded by the label: slow, and not what is tested).
    if (dts.size() > 1) {
      cac::tasks::TrialRecord ok;
      ok.outcome = cac::tasks::TrialOutcome::Success;
      ok.epochs = 3;
      ok.epochs_to_success = 3;
      ok.steps = 10;
      results[0] = ok;
    }
    s.push_back(cac::app::fig2_script(plan, results));
  }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(cac::fuzz::text_of(data, size));
  const std::string harmless(cac::app::gnuplot_text(text).size() - 2, 'x');
  const std::vector<std::string> bad = scripts_with(text);
  const std::vector<std::string> good = scripts_with(harmless);
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const cac::test::GnuplotScan b = cac::test::scan_gnuplot(bad[i]);
    if (b.open_literal || b.control_bytes || b.code != cac::test::scan_gnuplot(good[i]).code) {
      std::fprintf(stderr, "input text reached script %zu as code:\n%s\n", i, bad[i].c_str());
      std::abort();
    }
  }
  return 0;
}
