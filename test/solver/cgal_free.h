// Included last by every solver test: the solver layer (Local_global_solver.h, internal/*,
// Energy_terms.h, Closest_rotation_traits_3.h) must build with Eigen, CHOLMOD and TBB alone, and
// test_solver is not linked with CGAL. CGAL is installed in a system include directory, so a stray
// #include <CGAL/...> would still compile: this check is what catches it.
#ifndef ARAP_TEST_SOLVER_CGAL_FREE_H
#define ARAP_TEST_SOLVER_CGAL_FREE_H

#if defined(CGAL_VERSION_NR) || defined(CGAL_CONFIG_H) || defined(CGAL_BASIC_H)
#error "a CGAL header was included into a solver test: the solver layer must not need CGAL"
#endif

#endif
