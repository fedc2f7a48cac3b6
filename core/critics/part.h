// What a critic's .cpp includes to register itself: critic_part<C, P>, its entry for
// core/critics/registry.cpp.
#pragma once

#include <memory>
#include <string_view>
#include <type_traits>

#include "cac/base/params.h"
#include "cac/core/critics/registry.h"

namespace cac::core {

// The entry of critic C with params P: its defaults are P{}, and it is built by C's constructor
// (const P&, const CriticSetup&, Rng&), or (const P&, const CriticSetup&) if it draws nothing.
template <class C, class P>
CriticPart critic_part(std::string_view name, std::string_view summary) {
  return {name, summary, [] { return make_params_box<P>(); },
          [](const ParamsBox& p, const CriticSetup& setup, Rng& rng) -> std::unique_ptr<Critic> {
            if constexpr (std::is_constructible_v<C, const P&, const CriticSetup&, Rng&>) {
              return std::make_unique<C>(p.as<P>(), setup, rng);
            } else {
              (void)rng;
              return std::make_unique<C>(p.as<P>(), setup);
            }
          }};
}

}  // namespace cac::core
