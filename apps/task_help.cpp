// Help texts from the preset folder, filled when help is printed.
#include "cac/apps/task_help.h"

#include <utility>
#include <vector>

#include "cac/base/error.h"

namespace cac::app {

namespace {

struct Deferred {
  CLI::Option* opt;
  std::function<std::string()> text;
};

std::vector<Deferred>& deferred() {
  static std::vector<Deferred> list;
  return list;
}

}  // namespace

void describe_on_help(CLI::Option* opt, const std::string& before,
                      std::function<std::string()> text) {
  opt->description(before + " (`cac presets` lists them)");
  deferred().push_back({opt, std::move(text)});
}

void describe_for_help() {
  for (const Deferred& d : deferred()) {
    try {
      d.opt->description(d.text());
    } catch (const UsageError&) {
      // the preset folder is unreadable: the fallback stays, the command itself will say why
    }
  }
}

std::string task_choices() { return tasks::PresetStore::shipped().task_list(" | "); }

std::string per_task(const std::function<std::string(const tasks::TaskDef&)>& fn) {
  const tasks::PresetStore& store = tasks::PresetStore::shipped();
  std::string out;
  for (const std::string& name : store.task_names()) {
    out += (out.empty() ? "" : ", ") + name + ": " + fn(store.task(name));
  }
  return out;
}

}  // namespace cac::app
