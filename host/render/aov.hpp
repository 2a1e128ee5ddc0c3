// The AOVs (arbitrary output variables, docs/aov.md): the one list of their
// names and codes. The rasterizer passes the code to its kernels as -DCLR_AOV
// (the CLR_AOV_* values of kernels/clr_shared.h), the reference renderer
// switches on the enum, and the CLI, the Python module and error messages
// read the names from here.
#pragma once

#include "clr_shared.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace clr {

enum class Aov : int {
  color = CLR_AOV_COLOR,
  normal = CLR_AOV_NORMAL,
  depth = CLR_AOV_DEPTH,
  albedo = CLR_AOV_ALBEDO,
  diffuse = CLR_AOV_DIFFUSE,
  specular = CLR_AOV_SPECULAR,
  ambient = CLR_AOV_AMBIENT,
  emission = CLR_AOV_EMISSION,
  shadow = CLR_AOV_SHADOW,
  triangle_id = CLR_AOV_TRIANGLE_ID,
};

struct AovName {
  Aov aov;
  std::string_view name;
};

// In code order; `color` is the shaded image itself (the default, "" too).
inline constexpr std::array<AovName, 10> kAovNames{{
    {Aov::color, "color"},
    {Aov::normal, "normal"},
    {Aov::depth, "depth"},
    {Aov::albedo, "albedo"},
    {Aov::diffuse, "diffuse"},
    {Aov::specular, "specular"},
    {Aov::ambient, "ambient"},
    {Aov::emission, "emission"},
    {Aov::shadow, "shadow"},
    {Aov::triangle_id, "triangle-id"},
}};

constexpr bool aov_codes_follow_the_table() {
  for (std::size_t i = 0; i < kAovNames.size(); ++i)
    if (int(kAovNames[i].aov) != int(i))
      return false;
  return true;
}
static_assert(aov_codes_follow_the_table(), "kAovNames must list the AOVs in CLR_AOV_* code order");

inline std::optional<Aov> parse_aov(std::string_view name) {
  for (const AovName& entry : kAovNames)
    if (name == entry.name)
      return entry.aov;
  return std::nullopt;
}

inline std::string_view aov_name(Aov aov) {
  return kAovNames[std::size_t(aov)].name;
}

// "color, normal, ..., triangle-id", for error messages and help texts.
inline std::string aov_name_list() {
  std::string list;
  for (const AovName& entry : kAovNames)
    list += (list.empty() ? "" : ", ") + std::string(entry.name);
  return list;
}

} // namespace clr
