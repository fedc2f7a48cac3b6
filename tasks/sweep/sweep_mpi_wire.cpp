// The message encoding of sweep_mpi_wire.h.
#include "cac/tasks/sweep/sweep_mpi_wire.h"

#include <bit>
#include <cstring>

#include "cac/base/error.h"

namespace cac::tasks::mpi::wire {

Packed pack(std::size_t index, const TrialRecord& r) {
  return {static_cast<std::int64_t>(index),
          static_cast<std::int64_t>(r.outcome),
          r.epochs_to_success.has_value() ? 1 : 0,
          r.epochs_to_success.value_or(0),
          r.epochs,
          r.steps,
          std::bit_cast<std::int64_t>(r.wall_s)};
}

TrialRecord unpack(const Packed& p) {
  TrialRecord r;
  r.outcome = static_cast<TrialOutcome>(p[1]);
  if (p[2] != 0) r.epochs_to_success = static_cast<int>(p[3]);
  r.epochs = static_cast<int>(p[4]);
  r.steps = p[5];
  r.wall_s = std::bit_cast<double>(p[6]);
  return r;
}

void check(int rc, const char* what) {
  if (rc != 0) throw RuntimeFailure(std::string("MPI: ") + what + " failed");
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::vector<char> encode(const Header& h, const std::vector<Packed>& records,
                         const std::string& text) {
  std::vector<char> out(sizeof(Header) + records.size() * sizeof(Packed) + text.size());
  Header head = h;
  head.records = static_cast<std::int64_t>(records.size());
  head.text_bytes = static_cast<std::int64_t>(text.size());
  std::memcpy(out.data(), &head, sizeof(Header));
  if (!records.empty()) {
    std::memcpy(out.data() + sizeof(Header), records.data(), records.size() * sizeof(Packed));
  }
  if (!text.empty()) {
    std::memcpy(out.data() + sizeof(Header) + records.size() * sizeof(Packed), text.data(),
                text.size());
  }
  return out;
}

}  // namespace cac::tasks::mpi::wire
