// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_JSON_TEXT_H
#define ARAP_DEFORM_JSON_TEXT_H

// The statistics record of arap_deform: a nlohmann::ordered_json object, whose keys keep the order
// in which they were set (the order doc/arap_deform.md documents). No CGAL.

#include <nlohmann/json.hpp>

#include <string>

namespace arap_tool {

typedef nlohmann::ordered_json Stats;

/// The record as text, two spaces per level. Doubles that are not finite are written as null (as
/// nlohmann::json does), and bytes that are not valid UTF-8 (a path may hold any bytes) become U+FFFD
/// rather than an exception, so that the document is always valid JSON.
inline std::string json_text(const Stats& stats)
{
  return stats.dump(2, ' ', false, Stats::error_handler_t::replace) + "\n";
}

} // namespace arap_tool

#endif // ARAP_DEFORM_JSON_TEXT_H
