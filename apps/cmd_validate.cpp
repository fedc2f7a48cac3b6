// `cac validate`: runs the physics validation cases (sim/validation.h), prints the table and
// writes DIR/validation.csv; exit 1 if any case is out of tolerance.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cac/apps/cli_util.h"
#include "cac/apps/commands.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/sim/validation.h"

namespace cac::app {
namespace {

constexpr const char* kDefaultOutDir = "out/validate";

struct ValidateArgs {
  std::string out = kDefaultOutDir;
  bool overwrite = false;
};

void run_validate(const ValidateArgs& a) {
  // The folder rules of every command: locked while it runs, an earlier report kept unless
  // --overwrite replaces it.
  const OutDir claim(out_dir("--out", a.out), "validate", {"validation.csv"}, a.overwrite);
  const std::filesystem::path csv_path = claim.path() / "validation.csv";
  const std::vector<sim::ValidationRow> rows = sim::run_validation();
  write_file_atomic(csv_path, sim::validation_csv(rows));
  std::cout << sim::validation_table(rows);
  std::size_t failed = 0;
  for (const auto& r : rows) failed += r.pass ? 0 : 1;
  std::cout << "validate: " << rows.size() - failed << " of " << rows.size()
            << " within tolerance; wrote " << terminal_text(csv_path.string()) << "\n";
  std::cout.flush();
  if (failed > 0) {
    std::cerr << "cac: failure: validate: " << failed << " of " << rows.size()
              << " quantities out of tolerance (see " << excerpt_path(csv_path.string()) << ")\n";
    exit_code() = 1;
  }
}

void setup_validate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "validate",
      "Physics validation report: Bullet vs the exact equations, convergence order, RK4 mode, "
      "energy and momentum invariants, prescribed acceleration, pendulum period");
  cmd->footer(
      "Prints case, quantity, value, error, tolerance, ok; writes DIR/validation.csv; exits 1 "
      "if any quantity is out of tolerance.");
  auto args = std::make_shared<ValidateArgs>();
  cmd->add_option("--out", args->out, "Output directory DIR (created if missing)")
      ->capture_default_str();
  cmd->add_flag("--overwrite", args->overwrite,
                "Replace an earlier report (validation.csv) in --out (refused otherwise)");
  cmd->callback([args]() { run_validate(*args); });
}

}  // namespace

CAC_REGISTER_COMMAND("validate", 70, setup_validate)

}  // namespace cac::app
