// A registry of one kind of part as an explicit list: each entry names the part, says what it
// is in one line, and makes its default parameters (a Part with members name, summary and
// params()). The list is written out in one registry file per kind, not assembled by static
// self-registration, which a static library drops when nothing references the object file.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cac/base/params_box.h"

namespace cac {

template <class Part>
class PartList final : public PartSpace {
 public:
  // Throws std::logic_error on an empty list or a repeated name (a bug in the registry file).
  PartList(std::string noun, std::vector<Part> parts)
      : noun_(std::move(noun)), parts_(std::move(parts)) {
    if (parts_.empty()) throw std::logic_error("registry of " + noun_ + ": no part");
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (parts_[i].name == parts_[j].name) {
          throw std::logic_error("registry of " + noun_ + ": " + std::string(parts_[i].name) +
                                 " registered twice");
        }
      }
    }
  }

  std::string_view noun() const override { return noun_; }
  std::size_t size() const override { return parts_.size(); }
  std::string_view name(std::size_t i) const override { return parts_.at(i).name; }
  std::string_view summary(std::size_t i) const override { return parts_.at(i).summary; }
  std::unique_ptr<ParamsBox> make_params(std::size_t i) const override {
    return parts_.at(i).params();
  }

  const Part& operator[](std::size_t i) const { return parts_.at(i); }
  // The part a choice of this list holds.
  const Part& of(const Choice& c) const {
    if (&c.space() != this) throw std::logic_error("registry of " + noun_ + ": foreign choice");
    return parts_.at(c.index());
  }
  const std::vector<Part>& parts() const { return parts_; }

 private:
  std::string noun_;
  std::vector<Part> parts_;
};

}  // namespace cac

// The registry file of one kind of part: LIST(X) names each part function, X(f) per part, and
//   CAC_DECLARE_PARTS(CriticPart, LIST)        declares `CriticPart f();` for every part (each
//                                               defined in its part's .cpp)
//   CAC_PART_LIST(CriticPart, "critic", LIST)  is the PartList of them, in LIST's order
#define CAC_DECLARE_PART(f) cac_part_type f();
#define CAC_DECLARE_PARTS(Part, LIST) \
  using cac_part_type = Part; \
  LIST(CAC_DECLARE_PART)
#define CAC_PART_ENTRY(f) f(),
#define CAC_PART_LIST(Part, noun, LIST) ::cac::PartList<Part>(noun, {LIST(CAC_PART_ENTRY)})
