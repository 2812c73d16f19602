// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The JSON and text helpers that the studio's message, save and request code share
// (studio.cpp, studio_messages.cpp, studio_save.cpp).
#ifndef ARAP_STUDIO_STUDIO_JSON_H
#define ARAP_STUDIO_STUDIO_JSON_H

#include "studio.h"

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace arap_studio {
namespace studio_json {

using nlohmann::json;

// Invalid UTF-8 in a name (a file's) is replaced, not thrown on: a message is always sent.
inline std::string dump(const json& j)
{
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

inline json matrix_json(const std::array<double, 16>& m)
{
  return json(std::vector<double>(m.begin(), m.end()));
}

inline json settings_json(const Deformation_settings& s)
{
  return json{{"energy", s.energy},         {"alpha", s.alpha},           {"weights", s.weights},
              {"acceleration", s.acceleration}, {"mesher", s.mesher},     {"frame_budget_ms", s.frame_budget_ms},
              {"converge_to", s.converge_to}, {"tolerance", s.tolerance}, {"iterations", s.iterations}};
}

// A request refused: the message the page shows, no field named.
inline Protocol_error refusal(const std::string& message)
{
  return Protocol_error{message, "", std::nullopt};
}

} // namespace studio_json
} // namespace arap_studio

#endif // ARAP_STUDIO_STUDIO_JSON_H
