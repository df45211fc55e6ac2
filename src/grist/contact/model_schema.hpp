// What a contact slot model declares about itself (DESIGN.md "Contact models
// as slots"): its keyword, its parameters with units and bounds, which
// history fields it owns and what it needs from the engine. The registry
// (model_registry.hpp) lists these; scenario parsing, `grist check`,
// `grist models` and the table in docs/physics.md are all read from them.
#pragma once
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>

namespace grist {

enum class ContactSlot : std::uint8_t { Normal, Tangential, Rolling, Adhesion };
inline constexpr int kContactSlots = 4;
/// The scenario key that selects a slot's model (`contact_model.normal` ...).
constexpr std::string_view slotKey(ContactSlot s) {
  switch (s) {
    case ContactSlot::Normal: return "normal";
    case ContactSlot::Tangential: return "tangential";
    case ContactSlot::Rolling: return "rolling";
    case ContactSlot::Adhesion: return "adhesion";
  }
  return "?";
}

inline constexpr double kRequired = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// One model parameter. A number in [min, max] (exclusive bounds where
/// `minExclusive`), or, when `choices` is not empty, one of those words
/// (stored as its index). `defaultValue` NaN: the key is required.
struct ParamSpec {
  std::string_view key;
  std::string_view unit;
  std::string_view meaning;
  double defaultValue = kRequired;
  double min = 0;
  double max = kUnbounded;
  bool minExclusive = false;
  std::span<const std::string_view> choices = {};
  /// The first of a group of keys of which exactly one must be given
  /// (`stiffness` or `collision_time`); the group's members name it here.
  std::string_view oneOfGroup = {};
};

/// History fields of ContactHistory a model owns (the checkpoint stores them all).
enum HistoryField : std::uint8_t {
  kHistoryNone = 0,
  kHistoryShear = 1,       ///< tangential spring
  kHistoryRoll = 2,        ///< rolling spring
  kHistoryMaxOverlap = 4,  ///< largest overlap so far (Walton-Braun)
  kHistorySliding = 8,     ///< sliding flag
  kHistoryEngaged = 16,    ///< adhesive neck formed
  /// The fields the pair list keeps apart, only when a model owns one
  /// (NeighborList::keepsExtra).
  kHistoryExtra = kHistoryRoll | kHistoryMaxOverlap,
};

struct ModelInfo {
  ContactSlot slot;
  std::string_view keyword;
  std::string_view summary;  ///< one line for `grist models` and the docs table
  std::string_view source;   ///< the equation's source
  std::span<const ParamSpec> params;
  std::uint8_t history = kHistoryNone;
  /// Normal models: a linear spring whose stiffness is given (or follows
  /// from a collision time); the time step and contact time use it.
  bool linearStiffness = false;
  /// Adhesion models: pulls at a separation (the neighbour list keeps such pairs).
  bool actsAtDistance = false;
  /// Needs the Hertz normal slot (JKR corrects the Hertz force).
  bool requiresHertzNormal = false;
};

}  // namespace grist
