// Tests of the agent factory, save/load (round trip, rejected files, files written before the
// redesign), determinism of the weight trajectory and the allocation-free hot path.
#include "cac/core/agent.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/base/params.h"
#include "cac/core/actor_critic_agent.h"
#include "cac/core/algos/cac.h"
#include "cac/core/critics/cascade_critic.h"
#include "toy_task.h"

// Counts heap allocations of this thread, to prove that Agent::act allocates nothing. Counted
// where every allocation ends, the C heap: operator new, std::vector and Eigen (which calls
// malloc itself, never operator new) all reach malloc. AddressSanitizer owns malloc, so an ASan
// build counts through its allocation hook; any other build replaces malloc and its kin in this
// binary with wrappers around glibc's own entry points (glibc's documented way to replace it).
namespace {
thread_local long t_allocations = 0;
}  // namespace

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CAC_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CAC_TEST_ASAN 1
#endif

#ifdef CAC_TEST_ASAN
// The sanitizer runtime's hook interface (<sanitizer/allocator_interface.h>, which GCC 12 does
// not ship): called on every allocation and free of the process.
extern "C" int __sanitizer_install_malloc_and_free_hooks(  // NOLINT(readability-identifier-naming)
    void (*malloc_hook)(const volatile void*, std::size_t),
    void (*free_hook)(const volatile void*));
namespace {
void count_allocation(const volatile void* /*p*/, std::size_t /*n*/) { ++t_allocations; }
void ignore_free(const volatile void* /*p*/) {}
const bool kHooksInstalled =
    __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free) != 0;
}  // namespace
#else
// NOLINTBEGIN(readability-identifier-naming): glibc's and the C library's names
extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t count, std::size_t n);
void* __libc_realloc(void* p, std::size_t n);
void* __libc_memalign(std::size_t alignment, std::size_t n);
void __libc_free(void* p);

void* malloc(std::size_t n) noexcept {
  ++t_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) noexcept {
  ++t_allocations;
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  ++t_allocations;
  return __libc_realloc(p, n);
}
void free(void* p) noexcept { __libc_free(p); }
void* memalign(std::size_t alignment, std::size_t n) noexcept {
  ++t_allocations;
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  ++t_allocations;
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) noexcept {
  // posix_memalign's contract: a power of two that is a multiple of sizeof(void*).
  if (alignment == 0 || (alignment & (alignment - 1)) != 0 || alignment % sizeof(void*) != 0) {
    return EINVAL;
  }
  ++t_allocations;
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
// NOLINTEND(readability-identifier-naming)
namespace {
constexpr bool kHooksInstalled = true;
}  // namespace
#endif

namespace cac::core {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  fs::path d =
      fs::temp_directory_path() /
      ("cac_core_agent_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}

// FNV-1a over the bytes of every weight, folded over a trajectory.
struct Hasher {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  void add(const double* data, Eigen::Index n) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n) * sizeof(double); ++i) {
      h ^= bytes[i];
      h *= 0x100000001B3ULL;
    }
  }
};

void hash_weights(const Agent& agent, Hasher& h) {
  const auto& a = dynamic_cast<const ActorCriticAgent&>(agent);
  h.add(a.actor().output_weights().data(), a.actor().output_weights().size());
  if (const auto* s = dynamic_cast<const CriticSignal*>(&a.signal())) {
    if (const auto* c = dynamic_cast<const CascadeCritic*>(&s->critic())) {
      const RowMatrix u = c->hidden_weights();
      h.add(u.data(), u.size());
      h.add(c->readout_weights().data(), c->readout_weights().size());
    }
  }
}

std::uint64_t trajectory_hash(const AgentConfig& cfg, std::uint64_t seed, int episodes) {
  auto agent = make_agent(cfg, test::ToyTask::kDt, 2, 1, seed);
  test::ToyTask task;
  Rng rng(derive_seed(seed, {hash_tag("task")}));
  Hasher h;
  for (int e = 0; e < episodes; ++e) {
    task.run_episode(*agent, rng,
                     [&](int, const std::array<double, 2>&, double) { hash_weights(*agent, h); });
  }
  return h.h;
}

// Save mid-run (mid-episode, traces and RNG state included), load, and both continue with
// bit-identical actions and values.
TEST(Agent, SaveLoadRoundTripGivesIdenticalActionsAndValues) {
  const fs::path dir = temp_dir();
  for (const char* setting : {"critic_kind=cascade", "critic_kind=linear", "critic_kind=none",
                              "algo=pg", "actor_code.kind=rbf-odd"}) {
    AgentConfig cfg = test::configured(test::toy_agent_config(),
                                       {"actor.init_weight_range=0.2", "actor.hidden_units=2"});
    apply_setting(cfg, setting);
    auto a = make_agent(cfg, 0.01, 2, 1, 99);
    test::ToyTask task;
    Rng rng(1);
    for (int e = 0; e < 5; ++e) task.run_episode(*a, rng);
    a->begin_episode();
    double action = 0.0;
    const double x0[2] = {0.1, 0.2};
    a->act(x0, 0.0, std::span<double>(&action, 1));
    const fs::path file = dir / (std::string(setting) + ".json");
    save_agent(*a, file);
    auto b = load_agent(file);
    EXPECT_EQ(b->algo(), a->algo());
    EXPECT_EQ(b->observation_dim(), 2);
    for (int t = 0; t < 50; ++t) {
      const double x[2] = {0.01 * t, -0.02 * t};
      double act_a = 0.0, act_b = 0.0;
      a->act(x, t % 7 == 0 ? 0.3 : 0.0, std::span<double>(&act_a, 1));
      b->act(x, t % 7 == 0 ? 0.3 : 0.0, std::span<double>(&act_b, 1));
      ASSERT_EQ(act_a, act_b) << setting << " t = " << t;
      ASSERT_EQ(a->value(), b->value()) << setting;
      ASSERT_EQ(a->intrinsic_reward(), b->intrinsic_reward()) << setting;
    }
    EXPECT_EQ(a->to_json().dump(), b->to_json().dump()) << setting;
  }
  fs::remove_all(dir);
}

void expect_rejected(const fs::path& file, const std::string& content, const std::string& problem) {
  write_file_atomic(file, content);
  try {
    load_agent(file);
    FAIL() << "loaded a bad file: " << problem;
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
  }
}

TEST(Agent, CorruptTruncatedWrongVersionAndWrongShapeFilesAreRejected) {
  const fs::path dir = temp_dir();
  const AgentConfig cfg = test::toy_agent_config();
  auto agent = make_agent(cfg, 0.01, 2, 1, 5);
  const nlohmann::json good = agent->to_json();
  const std::string text = good.dump(1);
  const fs::path file = dir / "agent.json";

  expect_rejected(file, "\x01\x02 garbage {", "not valid JSON");
  expect_rejected(file, text.substr(0, text.size() / 2), "not valid JSON");
  expect_rejected(file, "[1, 2, 3]", "not a saved agent");
  expect_rejected(file, "{\"format\": \"something-else\"}", "not a saved agent");
  nlohmann::json j = good;
  j["format_version"] = 99;
  expect_rejected(file, j.dump(), "unsupported format_version 99");
  j = good;
  j["state"]["critic"]["hidden"][0]["weights"].push_back(0.0);
  expect_rejected(file, j.dump(), "wrong shape");
  j = good;
  j["obs_dim"] = 3;  // the weights no longer fit the declared observation size
  expect_rejected(file, j.dump(), "wrong shape");
  j = good;
  j["state"]["actor"]["output_weights"]["data"].push_back(0.0);
  expect_rejected(file, j.dump(), "wrong shape");
  j = good;
  j["config"]["critic"]["hidden_units"] = 5;
  expect_rejected(file, j.dump(), "wrong shape");
  j = good;
  j["config"]["actor"]["no_such_key"] = 1;
  expect_rejected(file, j.dump(), "unknown key");
  j = good;
  j["state"].erase("actor");
  expect_rejected(file, j.dump(), "missing");
  j = good;
  j["state"]["critic"]["readout"]["weights"][0] = "x";
  expect_rejected(file, j.dump(), "readout");
  j = good;
  j["config"]["critic"]["width"] = 1;  // a key no critic has
  expect_rejected(file, j.dump(), "unknown key 'critic.width'");
  j = good;
  j["config"]["critic"]["kind"] = "linear";  // its state is a cascade's
  expect_rejected(file, j.dump(), "cascade");
  try {
    load_agent(dir / "missing.json");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos);
  }
  fs::remove_all(dir);
}

// Every value of `part` is in `whole` at the same place (whole may hold more keys).
bool contains_all(const nlohmann::json& whole, const nlohmann::json& part) {
  if (!part.is_object()) return whole == part;
  if (!whole.is_object()) return false;
  for (auto it = part.begin(); it != part.end(); ++it) {
    if (!whole.contains(it.key()) || !contains_all(whole[it.key()], it.value())) return false;
  }
  return true;
}

// The weights of a saved critic in either layout, in one order: the hidden units' rows, then
// the readout (version 1 gathered them in matrices, version 2 keeps one state per unit).
std::vector<double> critic_weights(const nlohmann::json& c) {
  std::vector<double> w;
  auto add = [&](const nlohmann::json& a) {
    for (const auto& v : a) w.push_back(v.get<double>());
  };
  if (c.contains("hidden_weights")) {
    add(c["hidden_weights"]["data"]);
    add(c["readout_weights"]);
  } else if (c.contains("hidden")) {
    for (const auto& u : c["hidden"]) add(u["weights"]);
    add(c["readout"]["weights"]);
  } else if (c.contains("unit")) {
    add(c["unit"]["weights"]);
  } else if (c.contains("weights")) {
    add(c["weights"]);
  }
  return w;
}

// Policies of format version 1 (0.2.0 and before: cac with the cascade, pg, cac with the
// linear critic; the shipped cart-pole policy is older still) load into the same state: the
// actor and its noise generator as written, the critic's weights in the same order, every
// configuration value that still has a key; and the version 2 file written from it loads into
// an agent that continues bit for bit.
TEST(Agent, FilesOfTheFirstFormatVersionLoadIntoTheSameState) {
  const fs::path data(CAC_TEST_DATA_DIR);
  const fs::path dir = temp_dir();
  for (const char* name : {"cartpole_policy.json", "pg_policy_v1.json", "linear_policy_v1.json"}) {
    const nlohmann::json file = nlohmann::json::parse(read_file(data / name));
    ASSERT_EQ(file["format_version"], 1) << name;
    const auto agent = load_agent(data / name);
    const nlohmann::json now = agent->to_json();
    EXPECT_EQ(agent->algo(), file["algo"].get<std::string>());
    EXPECT_EQ(now["format_version"], kAgentFormatVersion);
    EXPECT_TRUE(contains_all(now["state"]["actor"], file["state"]["actor"])) << name;
    EXPECT_EQ(critic_weights(now["state"].value("critic", nlohmann::json::object())),
              critic_weights(file["state"].value("critic", nlohmann::json::object())))
        << name;
    const nlohmann::json& old_actor = file["config"]["actor"];
    for (const char* key : {"noise_std", "learning_rate", "hidden_units", "activation"}) {
      EXPECT_EQ(now["config"]["actor"][key], old_actor[key]) << name << " " << key;
    }
    const fs::path again = dir / name;
    save_agent(*agent, again);
    const auto reloaded = load_agent(again);
    const auto original = load_agent(data / name);
    for (int t = 0; t < 30; ++t) {
      std::vector<double> x(static_cast<std::size_t>(original->observation_dim()), 0.01 * t);
      double a = 0.0, b = 0.0;
      original->act(x, t % 5 == 0 ? -0.5 : 0.0, std::span<double>(&a, 1));
      reloaded->act(x, t % 5 == 0 ? -0.5 : 0.0, std::span<double>(&b, 1));
      ASSERT_EQ(a, b) << name << " t = " << t;
      ASSERT_EQ(original->value(), reloaded->value()) << name;
    }
  }
  fs::remove_all(dir);
}

// The same seed gives a bit-identical weight trajectory (hash of every weight after every
// step over several episodes); a different seed gives a different one. No golden value is
// asserted: the property is reproducibility, not a number copied from one run.
TEST(Agent, SameSeedGivesBitIdenticalWeightTrajectory) {
  for (const char* algo : {"cac", "pg"}) {
    AgentConfig cfg = test::toy_agent_config();
    set_param(cfg, "algo", algo);
    const auto h1 = trajectory_hash(cfg, 17, 10);
    const auto h2 = trajectory_hash(cfg, 17, 10);
    const auto h3 = trajectory_hash(cfg, 18, 10);
    EXPECT_EQ(h1, h2) << algo;
    EXPECT_NE(h1, h3) << algo;
    std::printf("%s trajectory hash (seed 17, 10 episodes): %016llx\n", algo,
                static_cast<unsigned long long>(h1));
  }
}

TEST(Agent, HotPathDoesNotAllocate) {
  ASSERT_TRUE(kHooksInstalled) << "the sanitizer refused the allocation hook";
  // The counter counts: one Eigen vector is one allocation.
  const long before_probe = t_allocations;
  {
    Eigen::VectorXd probe(64);
    // Escapes the buffer, so the optimizer cannot drop the malloc/free pair as unused.
    asm volatile("" : : "g"(probe.data()) : "memory");
  }
  ASSERT_GE(t_allocations - before_probe, 1);
  for (const char* setting :
       {"critic_kind=cascade", "critic_kind=linear", "algo=pg", "actor.hidden_units=3"}) {
    AgentConfig cfg = test::toy_agent_config();
    apply_setting(cfg, setting);
    auto agent = make_agent(cfg, 0.01, 2, 1, 3);
    const double x[2] = {0.1, -0.2};
    double action = 0.0;
    agent->begin_episode();
    agent->act(x, 0.0, std::span<double>(&action, 1));
    const long before = t_allocations;
    for (int t = 0; t < 1000; ++t)
      agent->act(x, t == 500 ? -1.0 : 0.0, std::span<double>(&action, 1));
    agent->end_episode(x, -1.0, EpisodeEnd::Terminated);
    agent->begin_episode();
    agent->act(x, 0.0, std::span<double>(&action, 1));
    agent->end_episode(x, 0.0, EpisodeEnd::Truncated);
    EXPECT_EQ(t_allocations - before, 0) << setting;
  }
}

TEST(Agent, NonFiniteWeightsAreDetected) {
  const AgentConfig defaults = test::toy_agent_config();
  auto agent = make_agent(defaults, 0.01, 2, 1, 3);
  EXPECT_TRUE(agent->finite());
  const double x[2] = {0.1, -0.2};
  double action = 0.0;
  agent->begin_episode();
  agent->act(x, 0.0, std::span<double>(&action, 1));
  agent->act(x, std::numeric_limits<double>::quiet_NaN(), std::span<double>(&action, 1));
  EXPECT_FALSE(agent->finite());
}

}  // namespace
}  // namespace cac::core
