// GoogleTest's type lists made from the package's energy lists (ARAP::Surface_energies,
// ARAP::Volume_energies), so that a typed test runs over every energy of a family, a new one
// included, without naming the tags.
#ifndef ARAP_TEST_ENERGY_TYPES_H
#define ARAP_TEST_ENERGY_TYPES_H

#include <ARAP/Energies/Energy_list.h>

#include <gtest/gtest.h>

#include <type_traits>

namespace arap_test {

template <class List, class Accepted = ARAP::Energy_list<>>
struct Without_smoothness_of;
template <class... Accepted>
struct Without_smoothness_of<ARAP::Energy_list<>, ARAP::Energy_list<Accepted...>>
{
  typedef ARAP::Energy_list<Accepted...> type;
};
template <class Tag, class... Rest, class... Accepted>
struct Without_smoothness_of<ARAP::Energy_list<Tag, Rest...>, ARAP::Energy_list<Accepted...>>
{
  typedef typename Without_smoothness_of<
    ARAP::Energy_list<Rest...>,
    std::conditional_t<Tag::smooth_rotations, ARAP::Energy_list<Accepted...>, ARAP::Energy_list<Accepted..., Tag>>>::type
    type;
};

template <class List>
struct Gtest_types_of;
template <class... Tags>
struct Gtest_types_of<ARAP::Energy_list<Tags...>>
{
  typedef ::testing::Types<Tags...> type;
};

/// Every tag of `List`, as a GoogleTest type list.
template <class List>
using Energy_types = typename Gtest_types_of<List>::type;

/// The tags of `List` without a rotation smoothness term (whose local-global rounds are a descent method).
template <class List>
using Energy_types_without_smoothness = typename Gtest_types_of<typename Without_smoothness_of<List>::type>::type;

} // namespace arap_test

#endif // ARAP_TEST_ENERGY_TYPES_H
