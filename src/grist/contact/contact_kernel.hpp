// One contact evaluated from its geometry, the pair's parameters and its
// history: the normal, adhesion, tangential and rolling slots composed at
// compile time. Each slot is a concrete model, or AnyModel, which picks the
// pair's model with a switch (runs whose pairs mix models); no virtual call.
#pragma once
#include <algorithm>
#include <type_traits>
#include <utility>

#include "grist/contact/model_registry.hpp"

namespace grist {

/// A slot whose model is read from each pair's PairParams::model.
struct AnyModel {};

namespace detail {
template <class List>
GRIST_ALWAYS_INLINE const auto& tupleOf(const PairParams& p) {
  if constexpr (std::is_same_v<List, NormalModels>) return p.normal;
  else if constexpr (std::is_same_v<List, TangentialModels>) return p.tangential;
  else if constexpr (std::is_same_v<List, RollingModels>) return p.rolling;
  else return p.adhesion;
}
template <class List, std::size_t I>
struct Nth;
template <class First, class... Rest>
struct Nth<ModelList<First, Rest...>, 0> {
  using type = First;
};
template <std::size_t I, class First, class... Rest>
struct Nth<ModelList<First, Rest...>, I> : Nth<ModelList<Rest...>, I - 1> {};

/// Call f(Model, params) for the slot's model: fixed, or the pair's.
template <class List, class M, class F>
GRIST_ALWAYS_INLINE auto callSlot(const PairParams& p, F&& f) {
  if constexpr (!std::is_same_v<M, AnyModel>) {
    return f(static_cast<M*>(nullptr), std::get<IndexIn<List, M>::value>(tupleOf<List>(p)));
  } else {
    constexpr ContactSlot slot = slotOf<List>();
    const std::size_t which = p.model[static_cast<int>(slot)];
    using First = typename Nth<List, 0>::type;
    decltype(f(static_cast<First*>(nullptr), std::get<0>(tupleOf<List>(p)))) out{};
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((which == I ? (out = f(static_cast<typename Nth<List, I>::type*>(nullptr), std::get<I>(tupleOf<List>(p))),
                      true)
                   : false) ||
       ...);
    }(std::make_index_sequence<List::size>{});
    return out;
  }
}
/// Whether one of the slots may own the rolling spring or the loading
/// history (the pair list stores them apart, NeighborList::keepsExtra).
template <class... M>
constexpr bool ownsExtraHistory() {
  auto owns = []<class S>(S*) {
    if constexpr (std::is_same_v<S, AnyModel>) return true;
    else return (S::info.history & kHistoryExtra) != 0;
  };
  return (owns(static_cast<M*>(nullptr)) || ...);
}
template <class M>
constexpr bool mayActAtDistance() {
  if constexpr (std::is_same_v<M, AnyModel>) return true;
  else return M::info.actsAtDistance;
}
}  // namespace detail

template <class N, class T, class R, class A>
GRIST_ALWAYS_INLINE ContactResult evaluateContact(const ContactGeometry& g, const PairParams& p, ContactHistory& h) {
  ContactResult out;
  const bool touching = !detail::mayActAtDistance<A>() || g.overlap > 0;
  NormalResult nr;
  if (touching)
    nr = detail::callSlot<NormalModels, N>(
        p, [&](auto* m, const auto& q) { return std::remove_pointer_t<decltype(m)>::evaluate(g, q, h); });
  const AdhesionResult ar = detail::callSlot<AdhesionModels, A>(
      p, [&](auto* m, const auto& q) { return std::remove_pointer_t<decltype(m)>::evaluate(g, q, h); });
  // The normal law's own force never pulls when it is clipped; adhesion is added to it.
  const double fnContact = nr.clip && nr.force < 0 ? 0.0 : nr.force;
  out.normalForce = fnContact + ar.force;
  if (!touching) {
    // Across a gap only the adhesive pull acts; no patch carries a spring.
    h.shear = Vec3{};
    h.roll = Vec3{};
    h.sliding = 0;
    return out;
  }
  const double load = std::max(fnContact + ar.frictionLoad, 0.0);
  out.tangentialForce = detail::callSlot<TangentialModels, T>(p, [&](auto* m, const auto& q) {
    return std::remove_pointer_t<decltype(m)>::evaluate(g, q, nr, load, h);
  });
  out.rollingTorque = detail::callSlot<RollingModels, R>(p, [&](auto* m, const auto& q) {
    return std::remove_pointer_t<decltype(m)>::evaluate(g, q, nr, load, h);
  });
  return out;
}

}  // namespace grist
