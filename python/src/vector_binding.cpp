// cac._cac.CartPoleVectorCore: n cart-poles stepped in one call on numpy arrays (the GIL
// released for a long step), auto-resetting as Gymnasium's vector API does by default (next-step
// mode: the step after an episode's end resets that environment, ignores its action and returns its
// first observation with reward 0 and neither flag). The analytic engine with the scaled
// observation steps as arrays (vector_batch.h); every other configuration one EnvCore per
// environment, on up to `threads` threads (vector_pool.h), Bullet's on one multibody per thread.
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "env_core.h"
#include "fast_call.h"
#include "numpy_io.h"
#include "vector_batch.h"
#include "vector_fast.h"
#include "vector_pool.h"

namespace cac::python {

namespace py = pybind11;

namespace {

// The largest vector env (docs/python.md): 2^20 environments. Beyond it the count is refused
// before anything is allocated; within it a lack of memory raises MemoryError.
constexpr long long kMaxEnvs = 1LL << 20U;
constexpr int kMaxThreads = 256;
// The fewest environments worth a thread's wake-up (some 10-50 us on a loaded machine): a Bullet
// env-step costs about 0.7 us, one of the analytic arrays about 25 ns.
constexpr std::size_t kMinChunkEnvCore = 64;
constexpr std::size_t kMinChunkBatch = 4096;
// A step of fewer nanoseconds' work than this keeps the GIL (a rough count per env-step: the
// analytic arrays' and an EnvCore's, Bullet's the dearest).
constexpr double kGilFreeWorkNs = 20000.0;
constexpr double kBatchEnvStepNs = 25.0;
constexpr double kEnvCoreStepNs = 600.0;

// An integer in [lo, hi] from Python (bools and non-integers refused): UsageError "WHAT must be
// ...".
long long read_count(const py::handle& v, long long lo, long long hi, const std::string& what) {
  const std::string range =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (PyBool_Check(v.ptr()) || PyIndex_Check(v.ptr()) == 0) {
    throw UsageError(what + " must be " + range + ", got a " +
                     py::str(py::type::of(v).attr("__name__")).cast<std::string>());
  }
  int overflow = 0;
  const py::int_ value(py::reinterpret_borrow<py::object>(v));
  const long long x = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow != 0 || x < lo || x > hi) {
    const std::string got = overflow > 0   ? "a number beyond 2^63"
                            : overflow < 0 ? "a number below -2^63"
                                           : std::to_string(x);
    throw UsageError(what + " must be " + range + ", got " + got);
  }
  return x;
}

Precision read_precision(const std::string& name) {
  if (name == "exact") return Precision::Exact;
  if (name == "fast") return Precision::Fast;
  throw UsageError("precision: expected 'exact' or 'fast', got '" + excerpt(name) + "'");
}

// "auto": the widest kernel this CPU runs; a named one must be among them.
Simd read_simd(const std::string& name) {
  if (name == "auto") return best_simd();
  const auto s = parse_simd(name);
  std::string runs;
  for (const Simd k : {Simd::Generic, Simd::Avx2, Simd::Avx512}) {
    if (simd_supported(k))
      runs += std::string(runs.empty() ? "" : ", ") + std::string(simd_name(k));
  }
  if (!s) {
    throw UsageError("simd: expected 'auto', 'generic', 'avx2' or 'avx512', got '" + excerpt(name) +
                     "'");
  }
  if (!simd_supported(*s)) {
    throw UsageError("simd: this CPU does not run '" + excerpt(name) + "' (it runs " + runs + ")");
  }
  return *s;
}

// The arrays a step returns: fresh ones, or the env's own (copy=False).
struct StepArrays {
  py::array_t<double> obs;
  py::array_t<double> rewards;
  py::array_t<bool> terminated;
  py::array_t<bool> truncated;

  StepArrays(py::ssize_t n, py::ssize_t dim)
      : obs({n, dim}), rewards(n), terminated(n), truncated(n) {}
  StepOutputs outputs() {
    return {obs.mutable_data(), rewards.mutable_data(), terminated.mutable_data(),
            truncated.mutable_data()};
  }
};

class VectorCore {
 public:
  VectorCore(std::size_t n, const tasks::CartPoleTaskParams& params, double dt, int threads,
             bool copy, Precision precision, Simd simd)
      : copy_(copy), simd_(simd) {
    if (AnalyticBatch::supports(params)) {
      batch_.emplace(n, params, dt, precision, simd);
      dim_ = batch_->observation_dim();
    } else {
      if (precision == Precision::Fast) {
        throw UsageError(
            "precision: 'fast' is for engine='analytic' with observation='scaled' (this "
            "configuration steps one task per environment): use precision='exact'");
      }
      envs_.reserve(n);
      // Bullet: each environment keeps its compact state, and each thread steps them on its
      // own multibody (sim::CompactBulletCartPole), which stays in the cache.
      for (std::size_t i = 0; i < n; ++i)
        envs_.emplace_back(params, dt, sim::BulletBody::PerThread);
      dim_ = envs_.front().task().observation_dim();
    }
    n_ = n;
    actions_.resize(n);
    if (!copy_) buffers_.emplace(ssize(), dim_);
    pool_ = std::make_unique<ChunkPool>(threads);
  }

  py::ssize_t ssize() const { return static_cast<py::ssize_t>(n_); }
  int observation_dim() const { return dim_; }
  int threads() const { return pool_->threads(); }
  bool batched() const { return batch_.has_value(); }
  std::string precision() const {
    return batch_ && batch_->precision() == Precision::Fast ? "fast" : "exact";
  }
  // The fast loop's kernel, or None.
  py::object simd() const {
    if (!batch_ || batch_->precision() != Precision::Fast) return py::none();
    return py::str(std::string(simd_name(batch_->simd())));
  }

  // seed None: every environment's next episode; an int S: environment i restarts from root
  // seed S + i (Gymnasium's rule; S + n - 1 must not pass 2^64 - 1, so no two collide); a
  // sequence: one seed (or None) per environment.
  py::array_t<double> reset(const py::object& seed) {
    const std::unique_lock<std::mutex> lock = take_busy();
    std::vector<std::optional<std::uint64_t>> seeds(n_);
    if (!seed.is_none() && py::isinstance<py::sequence>(seed) && !py::isinstance<py::str>(seed)) {
      const auto list = seed.cast<py::sequence>();
      if (list.size() != n_) {
        throw UsageError("seed: expected " + std::to_string(n_) + " seeds, got " +
                         std::to_string(list.size()));
      }
      for (std::size_t i = 0; i < n_; ++i) seeds[i] = read_seed(list[i]);
    } else if (const auto s = read_seed(seed)) {
      const std::uint64_t last = n_ - 1;
      if (*s > std::numeric_limits<std::uint64_t>::max() - last) {
        throw UsageError(
            "seed: environment i is reset with seed S + i, and S + " + std::to_string(last) +
            " passes 2^64 - 1 for S = " + std::to_string(*s) +
            ": give S <= " + std::to_string(std::numeric_limits<std::uint64_t>::max() - last));
      }
      for (std::size_t i = 0; i < n_; ++i) seeds[i] = *s + i;
    }
    py::array_t<double> fresh;
    if (copy_) fresh = py::array_t<double>({ssize(), static_cast<py::ssize_t>(dim_)});
    py::array_t<double>& obs = copy_ ? fresh : buffers_->obs;
    double* o = obs.mutable_data();
    const auto dim = static_cast<std::size_t>(dim_);
    for (std::size_t i = 0; i < n_; ++i) {
      if (batch_) {
        batch_->reset(i, seeds[i], o + i * dim);
      } else {
        const auto first = envs_[i].reset(seeds[i], std::nullopt);
        std::memcpy(o + i * dim, first.data(), first.size() * sizeof(double));
      }
    }
    was_reset_ = true;
    return obs;
  }

  py::tuple step(const py::handle& actions) {
    const std::unique_lock<std::mutex> lock = take_busy();
    if (!was_reset_) throw std::logic_error("step() before reset(): call reset() first");
    read_actions(actions);  // all finite, or nothing moves
    std::optional<StepArrays> fresh;
    if (copy_) fresh.emplace(ssize(), dim_);
    StepArrays& arrays = copy_ ? *fresh : *buffers_;
    const StepOutputs out = arrays.outputs();
    const double* a = actions_.data();
    {
      std::optional<py::gil_scoped_release> release;
      if (releases_gil()) release.emplace();
      if (batch_) {
        batch_->begin_step();
        pool_->run(n_, kMinChunkBatch,
                   [this, a, &out](std::size_t b, std::size_t e) { batch_->step(b, e, a, out); });
      } else {
        pool_->run(n_, kMinChunkEnvCore,
                   [this, a, &out](std::size_t b, std::size_t e) { step_envs(b, e, a, out); });
      }
    }
    return py::make_tuple(arrays.obs, arrays.rewards, arrays.terminated, arrays.truncated,
                          py::dict());
  }

  std::vector<int> episodes() const {
    std::vector<int> out(n_);
    for (std::size_t i = 0; i < n_; ++i) out[i] = batch_ ? batch_->episode(i) : envs_[i].episode();
    return out;
  }

 private:
  // step() runs without the GIL, so another Python thread may call reset() or step() meanwhile:
  // it waits here, with the GIL released (holding it would deadlock with the step that needs it
  // back to return).
  std::unique_lock<std::mutex> take_busy() {
    std::unique_lock<std::mutex> lock(busy_, std::try_to_lock);
    if (!lock.owns_lock()) {
      const py::gil_scoped_release release;
      lock.lock();
    }
    return lock;
  }

  // A float64 array of n numbers is copied by a SIMD loop that counts the numbers that are not
  // finite; anything else (and an array with such a number, for its message) through
  // read_numbers.
  void read_actions(const py::handle& actions) {
    if (py::array_t<double, py::array::c_style>::check_(actions)) {
      const auto a = py::reinterpret_borrow<py::array_t<double, py::array::c_style>>(actions);
      if (static_cast<std::size_t>(a.size()) == n_ &&
          copy_finite(simd_, n_, a.data(), actions_.data()) == 0) {
        return;
      }
    }
    read_numbers(actions, actions_, "actions");
  }

  // Whether a step lasts long enough to let other Python threads run meanwhile: releasing the
  // GIL and taking it back costs some hundred nanoseconds, as much as a few Bullet environments'
  // steps; a shorter step keeps it (another thread waits at most about kGilFreeWorkNs).
  bool releases_gil() const {
    const double per_env_ns = batch_ ? kBatchEnvStepNs : kEnvCoreStepNs;
    return static_cast<double>(n_) * per_env_ns > kGilFreeWorkNs;
  }

  void step_envs(std::size_t begin, std::size_t end, const double* a, const StepOutputs& out) {
    const auto dim = static_cast<std::size_t>(dim_);
    for (std::size_t i = begin; i < end; ++i) {
      EnvCore& env = envs_[i];
      std::span<const double> x;
      if (env.done()) {  // ended at the previous step: this step is its reset
        x = env.reset(std::nullopt, std::nullopt);
        out.rewards[i] = 0.0;
        out.terminated[i] = false;
        out.truncated[i] = false;
      } else {
        const tasks::StepResult s = env.step(a[i]);
        x = s.observation;
        out.rewards[i] = s.reward;
        out.terminated[i] = s.terminated;
        out.truncated[i] = s.truncated;
      }
      std::memcpy(out.obs + i * dim, x.data(), x.size() * sizeof(double));
    }
  }

  std::size_t n_ = 0;
  bool copy_ = true;
  std::optional<AnalyticBatch> batch_;  // the analytic engine's arrays, or
  std::vector<EnvCore> envs_;           // one environment each
  std::optional<StepArrays> buffers_;   // what step() and reset() return with copy=False
  std::vector<double> actions_;
  std::unique_ptr<ChunkPool> pool_;
  std::mutex busy_;  // one reset() or step() at a time
  int dim_ = 0;
  bool was_reset_ = false;
  Simd simd_ = Simd::Generic;
};

constexpr const char* kStepDoc =
    "step(actions) -> (observations (n, d), rewards (n,), terminated (n,), truncated (n,), "
    "info)";

}  // namespace

void bind_vector(py::module_& m) {
  py::class_<VectorCore>(m, "CartPoleVectorCore", "n cart-pole tasks stepped in one call")
      .def(py::init([](const py::handle& n, const std::string& task, const py::object& dt,
                       const std::string& engine, const py::handle& threads, bool copy,
                       const std::string& precision, const std::string& simd,
                       const py::kwargs& params) {
             const auto count = static_cast<std::size_t>(
                 read_count(n, 1, kMaxEnvs, "n: the number of environments"));
             const auto t =
                 static_cast<int>(read_count(threads, 1, kMaxThreads, "threads: the thread count"));
             const Precision p = read_precision(precision);
             const Simd s = read_simd(simd);
             return std::make_unique<VectorCore>(count, task_params(task, engine, params),
                                                 task_dt(task, dt), t, copy, p, s);
           }),
           py::arg("n"), py::arg("task") = "paper2014", py::arg("dt") = py::none(),
           py::arg("engine") = "bullet", py::arg("threads") = 1, py::arg("copy") = true,
           py::arg("precision") = "exact", py::arg("simd") = "auto")
      .def("reset", &VectorCore::reset, py::arg("seed") = py::none())
      .def("step", &VectorCore::step, py::arg("actions"))
      // step() without pybind11's dispatch, for CartPoleVectorEnv.step (fast_call.h).
      .def("step_function",
           [](const py::object& self) {
             return fast_method<&VectorCore::step>(self, self.cast<VectorCore&>(), "step",
                                                   "actions", kStepDoc);
           })
      .def_property_readonly("num_envs", &VectorCore::ssize)
      .def_property_readonly("observation_dim", &VectorCore::observation_dim)
      .def_property_readonly("threads", &VectorCore::threads)
      .def_property_readonly("batched", &VectorCore::batched)
      .def_property_readonly("precision", &VectorCore::precision)
      .def_property_readonly("simd", &VectorCore::simd)
      .def_property_readonly("episodes", &VectorCore::episodes);
  m.attr("MAX_VECTOR_ENVS") = kMaxEnvs;
}

}  // namespace cac::python
