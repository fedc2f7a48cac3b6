// `cac replay`: drives the cart-pole physics with an input sequence from a file or stdin and
// prints the trajectory as CSV (see docs/cli.md). All input is validated before any output;
// the output is streamed, so memory holds the input once and a fixed buffer, not the trajectory.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cac/apps/cli_util.h"
#include "cac/apps/commands.h"
#include "cac/base/enum_names.h"
#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/base/number.h"
#include "cac/sim/cartpole_engine.h"

namespace cac::app {
namespace {

struct ReplayOptions {
  std::string state;
  std::string forces;
  std::string step;
  std::string engine = "bullet";
  std::string integrator = "semi-implicit";
  std::string actuation = "force";
};

std::string read_stdin() {
  std::string text;
  char buf[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) {
    text.append(buf, n);
    if (text.size() > kMaxInputBytes) {
      throw UsageError("--forces -: stdin exceeds the limit of " + std::to_string(kMaxInputBytes) +
                       " bytes (64 MiB) of an input file");
    }
  }
  if (std::ferror(stdin) != 0) throw RuntimeFailure("--forces -: error reading stdin");
  return text;
}

// 17 significant digits: the file's format since its first version (it reads back exactly).
constexpr int kReplayDigits = 17;
// Output bytes gathered before a write: a 64 MiB input gives gigabytes of rows.
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

// The CSV on stdout, written a buffer at a time.
class RowWriter {
 public:
  RowWriter() {
    buf_.reserve(kFlushBytes + kFlushBytes / 8);
    buf_ = "t,x,x_dot,theta,theta_dot\n";
  }
  void add(double t, const sim::CartPoleState& s) {
    bool first = true;
    for (const double v : {t, s.x, s.x_dot, s.theta, s.theta_dot}) {
      if (!first) buf_ += ',';
      buf_ += format_significant(v, kReplayDigits);
      first = false;
    }
    buf_ += '\n';
    if (buf_.size() >= kFlushBytes) flush();
  }
  void flush() {
    if (std::fwrite(buf_.data(), 1, buf_.size(), stdout) != buf_.size() ||
        std::fflush(stdout) != 0) {
      throw RuntimeFailure("replay: error writing stdout");
    }
    buf_.clear();
  }

 private:
  std::string buf_;
};

// --engine keeps the wording of its first version, which differs from the task.engine key's.
sim::Engine parse_engine(const std::string& text) {
  if (const auto e = enum_from_name<sim::Engine>(text)) return *e;
  throw UsageError("--engine: unknown engine '" + text + "' (expected bullet or analytic)");
}

sim::Integrator parse_integrator(const std::string& text) {
  try {
    return parse_enum<sim::Integrator>("--integrator", text);
  } catch (const UsageError& e) {
    throw UsageError(std::string("--integrator: ") + e.what());
  }
}

void run_replay(const ReplayOptions& o) {
  // Parse and check everything first, so bad input never leaves half an output.
  const std::vector<double> v = parse_double_list("--state", o.state, 4);
  const sim::CartPoleState s0{v[0], v[1], v[2], v[3]};
  const double h = parse_double("--step", o.step);
  if (!(h > 0.0)) throw UsageError("--step: must be > 0 seconds, got '" + o.step + "'");
  const sim::Engine engine_kind = parse_engine(o.engine);
  const sim::Integrator integrator = parse_integrator(o.integrator);
  const auto actuation = parse_enum<sim::Actuation>("--actuation", o.actuation);
  const bool bullet = engine_kind == sim::Engine::Bullet;
  if (bullet && integrator == sim::Integrator::ExplicitEuler) {
    throw UsageError(
        "--integrator: euler is not available with --engine bullet (use semi-implicit or rk4, "
        "or --engine analytic)");
  }
  if (bullet && integrator == sim::Integrator::RK4 && actuation == sim::Actuation::Acceleration) {
    throw UsageError(
        "--integrator: rk4 with --engine bullet supports --actuation force only (Bullet's RK4 "
        "mode is wrong with motors)");
  }
  std::string text;
  try {
    text = o.forces == "-" ? read_stdin() : read_file(o.forces);
  } catch (const UsageError& e) {
    throw UsageError(std::string("--forces: ") + e.what());
  }
  // The whole input is checked before the first row is written, and read again as it is
  // replayed: the numbers are not kept.
  const std::string label = "--forces " + (o.forces == "-" ? "stdin" : o.forces);
  const std::size_t lines = for_each_number_line(label, text, [](double) {});
  // An empty file is a mistake (a wrong or truncated file); empty stdin is a pipeline that
  // produced no input, and replays as the initial state alone.
  if (lines == 0 && o.forces != "-") {
    throw UsageError("--forces " + o.forces + ": empty file (expected one number per line)");
  }

  auto engine = sim::make_engine(engine_kind, integrator, sim::CartPoleParams{});
  engine->reset(s0);
  RowWriter out;
  out.add(0.0, engine->state());
  std::size_t i = 0;
  for_each_number_line(label, text, [&](double input) {
    engine->step(actuation, input, h);
    ++i;
    const sim::CartPoleState s = engine->state();
    if (!sim::finite(s)) {
      // The rows so far may be on stdout already: the exit code and this line say they stop.
      out.flush();
      throw RuntimeFailure("replay: the physics diverged (non-finite state) at input line " +
                           std::to_string(i) + "; the rows before it are written");
    }
    // Time as step index times h, not a running sum, so it carries no accumulated rounding.
    out.add(static_cast<double>(i) * h, s);
  });
  out.flush();
}

void setup_replay(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("replay", "Drive the cart-pole physics with a given input sequence");
  cmd->footer(
      "Prints CSV t,x,x_dot,theta,theta_dot to stdout: the initial state at t=0, then one row "
      "per input line. Cart 1.0 kg, pole 0.1 kg uniform rod of half-length 0.5 m, g = 9.8, no "
      "friction.");
  auto o = std::make_shared<ReplayOptions>();
  cmd->add_option("--state", o->state, "Initial state X,XDOT,THETA,THETADOT [m, m/s, rad, rad/s]")
      ->required();
  cmd->add_option("--forces", o->forces,
                  "FILE or - (stdin): one number per line, applied for one step each: force [N] "
                  "or, with --actuation acceleration, cart acceleration [m/s^2]")
      ->required();
  cmd->add_option("--step", o->step, "Physics step H [s], > 0")->required();
  cmd->add_option("--engine", o->engine,
                  "bullet (Featherstone multibody, double precision) | analytic (exact "
                  "equations)")
      ->capture_default_str();
  cmd->add_option("--integrator", o->integrator,
                  "semi-implicit | euler (explicit, Gymnasium's default; analytic only) | rk4 "
                  "(bullet: force actuation only)")
      ->capture_default_str();
  cmd->add_option("--actuation", o->actuation, "force | acceleration")->capture_default_str();
  cmd->callback([o]() { run_replay(*o); });
}

}  // namespace

CAC_REGISTER_COMMAND("replay", 60, setup_replay)

}  // namespace cac::app
