# libice is built from one static library per module so that a change in one
# module recompiles only that module (and CGAL stays inside ice_mesh).
# Sources are globbed: adding a file to a module needs no CMake edit.

function(ice_module name)
  cmake_parse_arguments(M "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(ice_${name} STATIC ${srcs})
    target_include_directories(ice_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(ice_${name} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  else()  # a module not written yet: headers only
    add_library(ice_${name} INTERFACE)
    target_include_directories(ice_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(ice_${name} INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX ${M_DEPS})
  endif()
endfunction()

# The modules in layers, each linking only those below it (the include graph
# runs the same way; docs/architecture.md):
#   run -> scene -> step -> physics -> contact -> model -> mesh -> geometry -> util
#   run -> io -> contact;  analysis -> io
ice_module(util     DEPS hdf5::hdf5)
ice_module(geometry)
# CGAL stays private: its -frounding-math must not reach the solver's hot loops.
ice_module(mesh     DEPS ice_geometry ice_util PRIVATE_DEPS CGAL::CGAL)
ice_module(model    DEPS ice_geometry ice_mesh)
ice_module(contact  DEPS ice_model)
ice_module(physics  DEPS ice_model ice_contact)

# step.cpp, the time step driver, sits on top of the stage modules.
file(GLOB top_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ice_step STATIC ${top_srcs})
target_include_directories(ice_step PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ice_step PUBLIC ice_physics ice_contact)

# The commit the binaries are built from (ice::code_commit, ice/version.hpp),
# stamped at every build (commit.cmake).
add_custom_target(ice_commit_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/commit.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/commit.cpp
  COMMENT "" VERBATIM)
add_library(ice_commit STATIC ${CMAKE_CURRENT_BINARY_DIR}/commit.cpp)
add_dependencies(ice_commit ice_commit_stamp)
target_include_directories(ice_commit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

ice_module(io       DEPS ice_contact ice_commit nlohmann_json::nlohmann_json hdf5::hdf5)
ice_module(scene    DEPS ice_io ice_physics)
ice_module(analysis DEPS ice_io)
ice_module(run      DEPS ice_scene ice_step ice_io PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_library(ice INTERFACE)
target_link_libraries(ice INTERFACE ice_commit ice_util ice_geometry ice_mesh ice_model ice_contact ice_physics ice_step ice_io
                                    ice_scene ice_analysis ice_run)
add_library(ice::ice ALIAS ice)
