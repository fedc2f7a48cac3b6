// Nearest names by edit distance, on the whole dotted name and on its last segment.
#include "cac/base/suggest.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace cac {

namespace {

// A typed segment this short ("a", "x") is a substring of half the keys: containing it says
// nothing.
constexpr std::size_t kMinContainedChars = 3;
// A typed name longer than this is no typo of a key (the longest is ~40 characters), and the
// distance's cost grows with its length: an input file's 60 kB key gets no suggestion.
constexpr std::size_t kMaxTypedChars = 200;

std::string_view last_segment(std::string_view name) {
  const auto dot = name.rfind('.');
  return dot == std::string_view::npos ? name : name.substr(dot + 1);
}

// Edits allowed for a typed last segment to count as a typo of a known one: about one in
// three characters, at least one, so "amax" finds "a_max" but "nope" does not find "name".
std::size_t segment_budget(std::string_view typed) {
  return std::max<std::size_t>(1, typed.size() / 3);
}
// Edits allowed on the whole dotted name: one in four, as a name's dots and parents are
// rarely mistyped and a looser budget suggests every sibling of a long parent.
std::size_t name_budget(std::string_view typed) {
  return std::max<std::size_t>(1, typed.size() / 4);
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the dynamic programme: row[j] = distance(a[0..i), b[0..j)).
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];  // distance(a[0..i-1), b[0..j-1))
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> nearest_names(std::string_view name, const std::vector<std::string>& known,
                                       std::size_t max) {
  if (name.size() > kMaxTypedChars) return {};
  const std::string_view segment = last_segment(name);
  // (nearness, whole-name distance, position in `known`): sorted, nearest first.
  std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> near;
  for (std::size_t i = 0; i < known.size(); ++i) {
    const std::string_view k = known[i];
    if (k == name) continue;
    const std::string_view k_segment = last_segment(k);
    const std::size_t whole = edit_distance(name, k);
    const std::size_t by_segment = edit_distance(segment, k_segment);
    const bool contained =
        segment.size() >= kMinContainedChars && k_segment.find(segment) != std::string_view::npos;
    // A contained segment ranks as one edit away: "noise" means "noise_std" more surely than
    // the four inserted characters say.
    const std::size_t nearness = std::min({whole, by_segment, contained ? std::size_t{1} : whole});
    if (nearness <= segment_budget(segment) || whole <= name_budget(name) || contained) {
      near.emplace_back(nearness, whole, i);
    }
  }
  std::sort(near.begin(), near.end());
  std::vector<std::string> out;
  for (const auto& [nearness, whole, i] : near) {
    if (out.size() == max) break;
    out.push_back(known[i]);
  }
  return out;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known) {
  const std::vector<std::string> near = nearest_names(name, known);
  if (near.empty()) return "";
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (i > 0) out += i + 1 == near.size() ? " or " : ", ";
    out += near[i];
  }
  out += "?)";
  return out;
}

}  // namespace cac
