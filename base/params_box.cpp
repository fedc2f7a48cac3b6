// The choice of one registered part and its parameters: switching keeps the shared keys.
#include "cac/base/params_box.h"

#include <stdexcept>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"

namespace cac {

std::optional<std::size_t> PartSpace::find(std::string_view name) const {
  for (std::size_t i = 0; i < size(); ++i) {
    if (this->name(i) == name) return i;
  }
  return std::nullopt;
}

std::vector<std::string> PartSpace::names() const {
  std::vector<std::string> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) out.emplace_back(name(i));
  return out;
}

std::string PartSpace::choices(std::string_view separator) const {
  std::string out;
  for (std::size_t i = 0; i < size(); ++i) {
    if (i > 0) out += separator;
    out += name(i);
  }
  return out;
}

Choice::Choice(const PartSpace& space, std::string_view name) : space_(&space), index_(0) {
  const auto i = space.find(name);
  if (!i) {
    throw std::logic_error("no " + std::string(space.noun()) + " '" + std::string(name) +
                           "' registered");
  }
  index_ = *i;
  params_ = space.make_params(index_);
}

Choice::Choice(const Choice& other)
    : space_(other.space_),
      index_(other.index_),
      params_(other.params_->clone()),
      defaults_(other.defaults_) {}

Choice& Choice::operator=(const Choice& other) {
  if (this != &other) {
    space_ = other.space_;
    index_ = other.index_;
    params_ = other.params_->clone();
    defaults_ = other.defaults_;
  }
  return *this;
}

void Choice::set_defaults(std::vector<std::pair<std::string, std::string>> defaults) {
  defaults_ = std::move(defaults);
  apply_defaults(*params_);
}

void Choice::apply_defaults(ParamsBox& box) const {
  for (const auto& [key, text] : defaults_) {
    (void)box.set(SetRequest{key, key, text, nullptr}, "");  // an alternative without it: none
  }
}

void Choice::select(std::string_view name, std::string_view shown) {
  const auto i = space_->find(name);
  if (!i) {
    throw UsageError(std::string(shown) + ": unknown " + std::string(space_->noun()) + " '" +
                     excerpt(name) + "' (expected " + space_->choices() + ")");
  }
  if (*i == index_) return;
  std::unique_ptr<ParamsBox> next = space_->make_params(*i);
  apply_defaults(*next);
  next->carry_from(*params_);
  params_ = std::move(next);
  index_ = *i;
}

const void* ParamsBox::checked(const std::type_info& t) const {
  const void* p = data(t);
  if (p == nullptr) throw std::logic_error("a params box asked for a type it does not hold");
  return p;
}

}  // namespace cac
