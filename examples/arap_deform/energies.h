// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_DEFORM_ENERGIES_H
#define ARAP_DEFORM_ENERGIES_H

// The energies of arap_deform, as their tags declare them (include/ARAP/Energies/Surface_energy_tags.h
// and Volume_energy_tags.h): the --energy choices, their help, the notes and the dispatch to a tag all
// come from ARAP::Surface_energies and ARAP::Volume_energies, so that a new energy needs its tag and
// its builder and nothing here.

#include <ARAP/Energies/Energy_list.h>
#include <ARAP/Energies/Surface_energy_tags.h>
#include <ARAP/Energies/Volume_energy_tags.h>

#include <functional>
#include <string>
#include <vector>

namespace arap_tool {

typedef ARAP::Energy_list_join<ARAP::Surface_energies, ARAP::Volume_energies>::type All_energies;

struct Energy_info
{
  std::string name;
  std::string summary;
  ARAP::Energy_family family;
  bool smooth_rotations; // takes --alpha and --sr-update
};

inline const std::vector<Energy_info>& energies()
{
  static const std::vector<Energy_info> list = [] {
    std::vector<Energy_info> l;
    ARAP::for_each_energy(All_energies(), [&l](auto tag) {
      typedef decltype(tag) Tag;
      l.push_back({Tag::name(), Tag::summary(), Tag::family, Tag::smooth_rotations});
    });
    return l;
  }();
  return list;
}

// Null for a name no tag declares.
inline const Energy_info* find_energy(const std::string& name)
{
  for(const Energy_info& e : energies())
    if(e.name == name)
      return &e;
  return nullptr;
}

inline std::vector<std::string> energy_names()
{
  std::vector<std::string> names;
  for(const Energy_info& e : energies())
    names.push_back(e.name);
  return names;
}

// The names of the energies that `keep` selects, joined by `separator` (the last by `last`).
inline std::string energy_names_where(const std::function<bool(const Energy_info&)>& keep,
                                      const std::string& separator = ", ", const std::string& last = ", ")
{
  std::vector<std::string> names;
  for(const Energy_info& e : energies())
    if(keep(e))
      names.push_back(e.name);
  std::string text;
  for(std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? last : separator) + names[i];
  return text;
}

inline std::string energy_names_of(ARAP::Energy_family family, const std::string& last = ", ")
{
  return energy_names_where([family](const Energy_info& e) { return e.family == family; }, ", ", last);
}

// "sr-arap and tet-sr-arap": the energies that take --alpha and --sr-update.
inline std::string smooth_energy_names()
{
  return energy_names_where([](const Energy_info& e) { return e.smooth_rotations; }, ", ", " and ");
}

using ARAP::with_energy;

} // namespace arap_tool

#endif // ARAP_DEFORM_ENERGIES_H
