// Parameters as a tree of variants: a params object behind a small virtual interface
// (ParamsBox), the registered alternatives of one kind of part (PartSpace), and the choice of
// one of them with its own parameters (Choice). A params struct holds a Choice and lists it in
// its visit(); base/params.h reads and writes it by key. Light on purpose: a header that holds
// a Choice needs neither the alternatives' types nor the visitors.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace cac {

// What a dotted key of a params tree is (base/params.h lists them).
enum class KeyRole {
  Field,     // a value
  Selector,  // a value that decides which other keys exist (a choice's kind, a rule)
  Alias,     // an old name, read as the key in `doc`
  Retired,   // a key that is gone; `doc` says why
};

struct KeyInfo {
  std::string key;
  std::string doc;
  KeyRole role = KeyRole::Field;
  std::vector<std::string> choices;  // of a selector
  std::string value;                 // a selector's current value
};

// One key to set: its canonical dotted name, the name the user wrote (for messages), and the
// value as --set text or as a config file's JSON value (json != nullptr).
struct SetRequest {
  std::string_view key;
  std::string_view shown;
  std::string_view text;
  const nlohmann::json* json = nullptr;
};

// A params struct behind a virtual interface: base/params.h's Boxed<P> implements it with the
// struct's visit(), so the code of one alternative is compiled where that alternative is
// registered. Keys are full dotted keys; `prefix` is where the box is mounted ("agent.critic.").
class ParamsBox {
 public:
  virtual ~ParamsBox() = default;
  virtual std::unique_ptr<ParamsBox> clone() const = 0;
  // Sets r.key if this box has it; false if not. Throws UsageError for a bad value.
  virtual bool set(const SetRequest& r, const std::string& prefix) = 0;
  virtual void to_json(nlohmann::json& out) const = 0;  // merged into the object `out`
  // Appends its keys; `docs` fills the docs of fields and selectors (base/params_visit.h).
  virtual void list(const std::string& prefix, std::vector<KeyInfo>& out, bool docs) const = 0;
  // Appends the shape of its keys (base/params_visit.h's KeyShape).
  virtual void key_shape(std::string& out) const = 0;
  // Throws UsageError naming prefix + the first bad key.
  virtual void validate(std::string_view prefix) const = 0;
  // Takes the values of the keys `from` has too (a choice switching alternatives).
  virtual void carry_from(const ParamsBox& from) = 0;
  // The params struct if it is of type `t`, else nullptr.
  virtual const void* data(const std::type_info& t) const = 0;

  // The params struct; throws std::logic_error if it is not a P (a bug).
  template <class P>
  const P& as() const {
    return *static_cast<const P*>(checked(typeid(P)));
  }
  template <class P>
  P& as() {
    return *const_cast<P*>(static_cast<const P*>(checked(typeid(P))));  // NOLINT
  }

 private:
  const void* checked(const std::type_info& t) const;
};

// The registered alternatives of one kind of part (the critics, the algorithms, ...).
class PartSpace {
 public:
  virtual ~PartSpace() = default;
  virtual std::string_view noun() const = 0;  // "critic", for messages
  virtual std::size_t size() const = 0;
  virtual std::string_view name(std::size_t i) const = 0;
  virtual std::string_view summary(std::size_t i) const = 0;
  virtual std::unique_ptr<ParamsBox> make_params(std::size_t i) const = 0;

  std::optional<std::size_t> find(std::string_view name) const;
  std::vector<std::string> names() const;
  std::string choices(std::string_view separator = " | ") const;  // "cascade | linear | ..."
};

// One alternative of a PartSpace with its parameters (the defaults of that alternative first).
class Choice {
 public:
  // `name` must be registered (a default in code, not user input).
  Choice(const PartSpace& space, std::string_view name);
  Choice(const Choice& other);
  Choice& operator=(const Choice& other);
  Choice(Choice&&) noexcept = default;
  Choice& operator=(Choice&&) noexcept = default;
  ~Choice() = default;

  const PartSpace& space() const { return *space_; }
  std::size_t index() const { return index_; }
  std::string_view name() const { return space_->name(index_); }
  ParamsBox& params() { return *params_; }
  const ParamsBox& params() const { return *params_; }

  // Switches to alternative `name` with its defaults (and the owner's, below), keeping the
  // values of the keys both have; nothing changes if it is the current one. Throws UsageError
  // "<shown>: unknown <noun> 'x' (expected a | b)".
  void select(std::string_view name, std::string_view shown);
  // The owner's defaults for whichever alternative it holds: (key, --set text) pairs applied
  // to the current alternative now and to every one selected later, where it has the key
  // (cac's critics follow dt, a critic by itself does not).
  void set_defaults(std::vector<std::pair<std::string, std::string>> defaults);

  // The alternative's params struct; throws std::logic_error if it is not a P (a bug).
  template <class P>
  const P& as() const {
    return params_->as<P>();
  }
  template <class P>
  P& as() {
    return params_->as<P>();
  }
  template <class P>
  bool holds() const {
    return params_->data(typeid(P)) != nullptr;
  }

 private:
  void apply_defaults(ParamsBox& box) const;

  const PartSpace* space_;
  std::size_t index_;
  std::unique_ptr<ParamsBox> params_;
  std::vector<std::pair<std::string, std::string>> defaults_;
};

}  // namespace cac
