find_package(GTest REQUIRED)
include(GoogleTest)

set(ARAP_DATA_DIR ${PROJECT_SOURCE_DIR}/data)

# The tests, one folder per layer, one executable per folder:
#   solver/    test_solver    Local_global_solver, internal/, Closest_rotation_traits_3; no CGAL
#   io/        test_io        the Botsch08 readers (ARAP/IO/Botsch08.h); no CGAL
#   builders/  test_builders  the surface and volume energy builders, without a deformation object
#   fronts/    test_fronts    Surface_deformation_3 and deform_surface, and CGAL's deformation as oracle
#   volume/    test_volume    Volume_deformation_3, its TetrahedralMesh models, the TetGen bridge and
#                             deform_surface_through_volume (volume.cmake: needs TetGen)
# Helpers that more than one layer uses are in support/.
#
# Executables and translation units are few on purpose: a CGAL-heavy translation unit is slow to
# build, mostly from instantiating the deformation classes and the solver, which every translation
# unit does again. So the files of a layer, one concern each, are compiled together as one unity group
# (arap_unity_group); only the CGAL oracle gets a translation unit of its own beside the surface
# front's, so that two cores build them at once. (The top-level Makefile builds the targets named on
# `cmake --build --target` one after the other: only the translation units of one target build in
# parallel.)

# NO_PRETTY_VALUES: CTest names parameterised tests by their name generators (readable and stable),
# not by the printed parameter.
# LABELS: extra CTest labels of the executable's tests (scripts/test_sanitizers.sh runs the label
# memory, with tool and fuzz).
function(arap_discover_tests name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LABELS")
  set(properties TIMEOUT 1200)
  if(arg_LABELS)
    list(APPEND properties LABELS ${arg_LABELS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES ${properties})
endfunction()

# A test executable of the CGAL-level code, from the given sources.
# RUNS: the programs its tests run (arap_deform, arap_studio; the list may be empty when a program is
# not built). The sources then compile as the object library <name>_objects, which does not wait for
# those programs: only the link does. A CGAL-heavy
# test unit that waited for them would start last and end the build alone. What the sources need
# more (definitions, include folders) goes to <name>_objects, PUBLIC libraries too.
# LABELS: as for arap_discover_tests().
function(arap_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "RUNS;LABELS")
  set(compiled ${name})
  if("RUNS" IN_LIST ARGN)
    set(compiled ${name}_objects)
    add_library(${compiled} OBJECT ${arg_UNPARSED_ARGUMENTS})
    add_executable(${name})
    target_link_libraries(${name} PRIVATE ${compiled})
    if(arg_RUNS)
      add_dependencies(${name} ${arg_RUNS})
    endif()
  else()
    add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  endif()
  target_link_libraries(${compiled} PUBLIC ARAP::ARAP ARAP_compiled_solver GTest::gtest PRIVATE ARAP_warnings)
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${compiled} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${compiled} PRIVATE ARAP_DATA_DIR="${ARAP_DATA_DIR}")
  arap_discover_tests(${name} LABELS ${arg_LABELS})
endfunction()

# A test executable of a layer that must build without CGAL: the package's headers, Eigen, and TBB
# and CHOLMOD as ARAP::ARAP uses them, but not ARAP::ARAP itself, which brings CGAL.
function(arap_add_cgal_free_gtest name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ARAP_compiled_solver ARAP_warnings GTest::gtest GTest::gtest_main)
  # Mesh-free code (the solver's arrays, the readers): where memory errors live, run instrumented.
  arap_discover_tests(${name} LABELS memory)
endfunction()

# Compiles the given sources of `target` as one translation unit. Their file-local names share one
# namespace there, so they must differ. (Before CMake 3.18, which has no groups, CMake batches all of
# the target's sources instead: slower to build, same tests.)
function(arap_unity_group target group)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set_source_files_properties(${ARGN} PROPERTIES UNITY_GROUP ${group})
endfunction()

# Each solver test includes solver/cgal_free.h last, which fails the build if a CGAL header came in.
set(ARAP_SOLVER_TESTS solver/local_global_solver.cpp solver/spd_factorization.cpp solver/closest_rotations.cpp
                      solver/sweep_schedule.cpp solver/large_array.cpp solver/stopping_rule.cpp
                      solver/newton_krylov.cpp solver/rigidity_errors.cpp)
arap_add_cgal_free_gtest(test_solver ${ARAP_SOLVER_TESTS})
arap_unity_group(test_solver solver ${ARAP_SOLVER_TESTS})

arap_add_cgal_free_gtest(test_io io/botsch08_readers.cpp)

# Two translation units, not a unity group: their file-local names would clash in one.
arap_add_gtest(test_builders builders/surface_energy.cpp builders/volume_energy.cpp)
# Small closed-form problems: -O1 builds sooner and runs them as fast.
target_compile_options(test_builders PRIVATE $<$<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU,Clang>>:-O1>)

set(ARAP_FRONT_TESTS fronts/genericity.cpp fronts/invariants.cpp fronts/acceleration.cpp
                     fronts/implementation_choices.cpp fronts/weights.cpp fronts/bad_input.cpp
                     fronts/deform_surface.cpp fronts/rigidity_and_handles.cpp fronts/intrinsic_delaunay.cpp
                     fronts/vertex_copies.cpp fronts/energy_of_its_own.cpp)
# The oracle (CGAL::Surface_mesh_deformation) in a translation unit of its own, beside the group,
# with the drop-in (ARAP::Surface_mesh_deformation), whose default is the same class as the front's.
arap_add_gtest(test_fronts ${ARAP_FRONT_TESTS} fronts/cgal_equality.cpp fronts/drop_in.cpp)
arap_unity_group(test_fronts fronts ${ARAP_FRONT_TESTS})
arap_unity_group(test_fronts oracle fronts/cgal_equality.cpp fronts/drop_in.cpp)
# An energy tag of the wrong family is refused at compile time, with the front's message: the test
# builds a program that must not compile.
add_executable(energy_of_the_wrong_family EXCLUDE_FROM_ALL fronts/wrong_family.cpp)
target_link_libraries(energy_of_the_wrong_family PRIVATE ARAP::ARAP)
# The front's static_assert is the first error: stop there, unoptimised (the rest would be cost only).
target_compile_options(energy_of_the_wrong_family PRIVATE -fmax-errors=1 -O0)
add_test(NAME energy_of_the_wrong_family
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target energy_of_the_wrong_family)
set_tests_properties(energy_of_the_wrong_family PROPERTIES PASS_REGULAR_EXPRESSION "Volume_deformation_3 takes a volume energy tag")
find_package(OpenMesh CONFIG QUIET)
if(OpenMesh_FOUND)
  target_compile_definitions(test_fronts PRIVATE ARAP_TEST_OPENMESH)
  target_link_libraries(test_fronts PRIVATE OpenMeshCore)
endif()

# The headers' includes follow the layers of doc/design.md.
add_test(NAME include_graph COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include/ARAP
                                    -P ${CMAKE_CURRENT_SOURCE_DIR}/include_graph.cmake)

# A consumer project built against an installed copy of the package.
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600)

foreach(fragment tool.cmake studio.cmake volume.cmake manual.cmake fuzz.cmake python.cmake cgal_examples.cmake)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
    include(${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
  endif()
endforeach()
