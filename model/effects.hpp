// The effects a scene may ask for, as a closed set, and their dependencies (friction and conduction need contact, expansion needs conduction).
// A case lists the effects it needs; what the run allocates and computes follows from that set
// (coupling/schedule.hpp), never from flags set elsewhere. Below both io (which reads the set) and
// coupling (which turns it into the run's schedule).
#pragma once
#include <array>
#include <bitset>
#include <optional>
#include <string>
#include <string_view>

namespace tpd::model {

enum class Effect : std::size_t { contact, friction, gravity, conduction, expansion, count_ };
using EffectSet = std::bitset<static_cast<std::size_t>(Effect::count_)>;

inline bool has(const EffectSet& set, Effect e) { return set.test(static_cast<std::size_t>(e)); }
inline void add(EffectSet& set, Effect e) { set.set(static_cast<std::size_t>(e)); }

namespace detail {
inline constexpr std::array<std::string_view, static_cast<std::size_t>(Effect::count_)> names = {
    "contact", "friction", "gravity", "conduction", "expansion"};
}

inline std::string_view effect_name(Effect e) { return detail::names[static_cast<std::size_t>(e)]; }

inline std::optional<Effect> effect_from_name(std::string_view name) {
  for (std::size_t k = 0; k < detail::names.size(); ++k)
    if (detail::names[k] == name) return static_cast<Effect>(k);
  return std::nullopt;
}

inline std::string effect_names_allowed() {
  std::string s;
  for (std::string_view n : detail::names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

inline std::string check_dependencies(const EffectSet& set) {
  if (has(set, Effect::friction) && !has(set, Effect::contact)) return "effect 'friction' needs effect 'contact'";
  if (has(set, Effect::conduction) && !has(set, Effect::contact))
    return "effect 'conduction' needs effect 'contact' (heat flows through the Hertz contacts)";
  if (has(set, Effect::expansion) && !has(set, Effect::conduction))
    return "effect 'expansion' needs effect 'conduction' (radii follow the temperatures)";
  return {};
}

}  // namespace tpd::model
