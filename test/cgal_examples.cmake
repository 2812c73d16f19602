# CGAL 5.5's own Surface_mesh_deformation programs, ported mechanically to ARAP::Surface_mesh_deformation
# and compared with CGAL's run of the same programs. Their sources are GPL and stay out of the
# repository: they are extracted at configure time from the archives that Debian's libcgal-demo
# installs, and port.cmake makes of them one translation unit for CGAL's originals (the oracle) and
# one for the ports (the namespace and the include changed, nothing else).
#
#   cgal_program.<name>.cgal     CGAL's program in its own folder
#   cgal_program.<name>.arap     the port in its own folder
#   cgal_program.<name>.match    every mesh the two wrote, within 1e-8 of the bounding-box diagonal
#
# They are compiled without NDEBUG: CGAL's programs and tests check with assert.
# CGAL's own tests of the package are not installed by Debian; test/fronts/drop_in.cpp holds the
# equivalent of its Cactus deformation session, with CGAL as the oracle instead of stored meshes.
option(ARAP_BUILD_CGAL_PROGRAMS "Port, build and compare CGAL's own Surface_mesh_deformation programs" ON)
if(NOT ARAP_BUILD_CGAL_PROGRAMS)
  return()
endif()
set(ARAP_CGAL_DOC_DIR /usr/share/doc/libcgal-dev CACHE PATH "Where libcgal-demo puts examples.tar.gz, demo.tar.gz and data.tar.gz")

set(cgal_archives ${ARAP_CGAL_DOC_DIR}/examples.tar.gz ${ARAP_CGAL_DOC_DIR}/demo.tar.gz ${ARAP_CGAL_DOC_DIR}/data.tar.gz)
foreach(archive IN LISTS cgal_archives)
  if(NOT EXISTS ${archive})
    message(STATUS "CGAL's deformation programs not ported: ${archive} is missing (Debian package libcgal-demo)")
    return()
  endif()
endforeach()

set(cgal_work ${CMAKE_CURRENT_BINARY_DIR}/cgal_programs)
set(cgal_examples ${cgal_work}/src/examples/Surface_mesh_deformation)
set(cgal_demo ${cgal_work}/src/demo/Surface_mesh_deformation/deform_mesh_for_botsch08_format.cpp)
set(cgal_data ${cgal_work}/src/data)
if(NOT EXISTS ${cgal_examples}/CMakeLists.txt OR NOT EXISTS ${cgal_demo} OR NOT EXISTS ${cgal_data}/meshes/cactus.off)
  file(MAKE_DIRECTORY ${cgal_work}/src)
  foreach(member examples.tar.gz:examples/Surface_mesh_deformation demo.tar.gz:demo/Surface_mesh_deformation
                 data.tar.gz:data/meshes/plane.off data.tar.gz:data/meshes/cactus.off)
    string(REPLACE ":" ";" member ${member})
    list(GET member 0 archive)
    list(GET member 1 path)
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${ARAP_CGAL_DOC_DIR}/${archive} ${path}
                    WORKING_DIRECTORY ${cgal_work}/src RESULT_VARIABLE failed)
    if(failed)
      message(FATAL_ERROR "cannot extract ${path} from ${ARAP_CGAL_DOC_DIR}/${archive}")
    endif()
  endforeach()
endif()

# <name>|<source>|<arguments>...; each program gets the data/ folder beside its source, if any, as ./data.
set(cgal_programs
    all_roi_assign_example|${cgal_examples}/all_roi_assign_example.cpp
    all_roi_assign_example_Surface_mesh|${cgal_examples}/all_roi_assign_example_Surface_mesh.cpp
    all_roi_assign_example_custom_polyhedron|${cgal_examples}/all_roi_assign_example_custom_polyhedron.cpp
    custom_weight_for_edges_example|${cgal_examples}/custom_weight_for_edges_example.cpp
    deform_polyhedron_with_custom_pmap_example|${cgal_examples}/deform_polyhedron_with_custom_pmap_example.cpp
    k_ring_roi_translate_rotate_example|${cgal_examples}/k_ring_roi_translate_rotate_example.cpp
    k_ring_roi_translate_rotate_Surface_mesh|${cgal_examples}/k_ring_roi_translate_rotate_Surface_mesh.cpp
    deform_mesh_for_botsch08_format_sre_arap|${cgal_examples}/deform_mesh_for_botsch08_format_sre_arap.cpp
    deform_mesh_for_botsch08_format|${cgal_demo}|${cgal_data}/meshes/cactus.off|${cgal_examples}/data/cactus.sel|${cgal_examples}/data/cactus.def)
find_package(OpenMesh CONFIG QUIET)
if(OpenMesh_FOUND)
  list(APPEND cgal_programs all_roi_assign_example_with_OpenMesh|${cgal_examples}/all_roi_assign_example_with_OpenMesh.cpp)
else()
  message(STATUS "CGAL's OpenMesh deformation example not ported: OpenMesh not found")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/cgal_examples/port.cmake)
foreach(side cgal arap)
  string(TOUPPER ${side} namespace)
  arap_port_cgal_sources(OUTPUT ${cgal_work}/${side}_programs.cpp NAMESPACE ${namespace} ENTRIES ${cgal_programs})
  add_executable(cgal_programs_${side} ${cgal_work}/${side}_programs.cpp)
  target_link_libraries(cgal_programs_${side} PRIVATE ARAP::ARAP)
  target_include_directories(cgal_programs_${side} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Asserts live, as in CGAL's own builds of these programs. -O1: unoptimized, CGAL's programs take
  # longer to run than the build would save; -O3's optimisation is half of the build of each side,
  # and the programs run in a tenth of a second.
  if(MSVC)
    target_compile_options(cgal_programs_${side} PRIVATE /UNDEBUG)
  else()
    target_compile_options(cgal_programs_${side} PRIVATE -UNDEBUG $<$<CONFIG:Release>:-O1>)
  endif()
  if(OpenMesh_FOUND)
    target_link_libraries(cgal_programs_${side} PRIVATE OpenMeshCore)
  endif()
endforeach()

foreach(entry IN LISTS cgal_programs)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 source)
  get_filename_component(source_dir ${source} DIRECTORY)
  set(data "")
  if(EXISTS ${source_dir}/data)
    set(data ${source_dir}/data)
  endif()
  foreach(side cgal arap)
    add_test(NAME cgal_program.${name}.${side}
             COMMAND cgal_programs_${side} run ${name} ${cgal_work}/run/${side}/${name} ${data})
    set_tests_properties(cgal_program.${name}.${side} PROPERTIES FIXTURES_SETUP cgal_program.${name}.${side}
                         ENVIRONMENT CGAL_DATA_DIR=${cgal_data} TIMEOUT 1200)
  endforeach()
  add_test(NAME cgal_program.${name}.match
           COMMAND cgal_programs_arap compare ${cgal_work}/run/cgal/${name} ${cgal_work}/run/arap/${name} 1e-8)
  set_tests_properties(cgal_program.${name}.match PROPERTIES
                       FIXTURES_REQUIRED "cgal_program.${name}.cgal;cgal_program.${name}.arap")
endforeach()
