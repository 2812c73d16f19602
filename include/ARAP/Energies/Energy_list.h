// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef ARAP_ENERGY_LIST_H
#define ARAP_ENERGY_LIST_H

/// \file Energies/Energy_list.h
/// \brief What every energy tag declares about itself, and lists of tags to iterate over.
///
/// An energy tag (`energy_tags.h`, `volume_energy_tags.h`) is the one place where an energy is
/// declared: its name, the mesh it deforms, its rotation cells and whether it has a smoothness term
/// are static members of the tag, and the fronts, the builders and the command-line tool read them
/// from there (@ref ARAPEnergyBuilder "adding an energy").

#include <string>

namespace ARAP {

/// \brief The default weight alpha of the rotation smoothness term (SR-ARAP, tet SR-ARAP): CGAL's 0.02
/// (`ARAP::parameters::sr_alpha`, `set_sr_alpha()`, the tool's `--alpha`, Python's `alpha`).
constexpr double default_sr_alpha = 0.02;

/// \brief The kind of mesh an energy deforms.
enum class Energy_family
{
  surface, ///< a triangle surface: `Surface_deformation_3`
  volume   ///< a tetrahedral mesh: `Volume_deformation_3`
};

/// \brief What the rotation cells of an energy are.
enum class Rotation_cells
{
  vertices,  ///< one rotation per vertex of the region of solution
  tetrahedra ///< one rotation per tetrahedron with a vertex in the region of interest
};

/// \brief A list of energy tags, e.g. `Surface_energies` and `Volume_energies`.
/// \tparam Tags energy tags.
template <class... Tags>
struct Energy_list
{};

/// \brief Calls `f(Tag())` for every tag of `List`, in order.
///
/// For instance a command-line tool lists the energies' names, or dispatches a name to its tag.
/// \tparam Tags the tags of the list (deduced).
/// \tparam F a function object callable with every tag.
/// \param f the function, called once per tag.
template <class... Tags, class F>
void for_each_energy(Energy_list<Tags...>, F&& f)
{
  (f(Tags()), ...);
}

/// \brief Calls `f(Tag())` for the tag of `List` whose `name()` is `name`, e.g. to dispatch the
/// tool's `--energy` or the Python module's `energy=` to a tag.
/// \tparam List an `Energy_list`.
/// \tparam F a function object callable with every tag of `List`.
/// \param list the list.
/// \param name the energy's name.
/// \param f the function, called at most once.
/// \return whether a tag of `list` has that name.
template <class List, class F>
bool with_energy(List list, const std::string& name, F&& f)
{
  bool found = false;
  for_each_energy(list, [&](auto tag) {
    if(!found && name == decltype(tag)::name())
    {
      found = true;
      f(tag);
    }
  });
  return found;
}

/// \brief The concatenation of energy lists.
/// \tparam Lists `Energy_list`s.
template <class... Lists>
struct Energy_list_join;
/// \brief One list is itself.
template <class... Tags>
struct Energy_list_join<Energy_list<Tags...>>
{
  typedef Energy_list<Tags...> type; ///< the list
};
/// \brief Two or more lists: the first two joined, then the rest.
template <class... A, class... B, class... Rest>
struct Energy_list_join<Energy_list<A...>, Energy_list<B...>, Rest...>
{
  typedef typename Energy_list_join<Energy_list<A..., B...>, Rest...>::type type; ///< the list
};

} // namespace ARAP

#endif // ARAP_ENERGY_LIST_H
