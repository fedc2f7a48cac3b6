// "Did you mean ...?" for a mistyped name: the known names nearest to it, for the messages
// that refuse an unknown --set key or config key.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cac {

// Suggestions a refusal lists at most: more would bury the one that was meant.
inline constexpr std::size_t kMaxSuggestions = 3;

// Levenshtein distance (insertions, deletions, substitutions; each costs 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

// Up to `max` names of `known` near `name`, nearest first. Dotted names ("agent.actor.noise_std")
// are compared whole and by their last segment, so a key under the wrong parent or a key
// missing its parent is found; a known last segment that contains the typed one ("noise" in
// "noise_std") counts as near. Ties go to the smaller whole-name distance, then to the order
// of `known`.
std::vector<std::string> nearest_names(std::string_view name, const std::vector<std::string>& known,
                                       std::size_t max = kMaxSuggestions);

// " (did you mean A, B or C?)" for nearest_names(name, known), or "" if none is near.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

}  // namespace cac
