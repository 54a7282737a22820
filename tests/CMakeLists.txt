# Tests mirror the source tree: tests/unit/<module>/*_test.cpp is one Catch2
# executable per module (libice/src/<module>); tests/verification/*_test.cpp
# are analytic simulations; tests/regression/*_test.cpp whole-tool runs. Each
# TEST_CASE is one ctest test. Tests may include the library's private
# headers (libice/src), e.g. the contact pipeline's.
include(Catch)

add_library(ice_test_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
target_link_libraries(ice_test_main PUBLIC Catch2::Catch2)
target_compile_definitions(ice_test_main PUBLIC
  ICE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ICE_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Under the sanitizers, leaks inside system libraries we cannot fix are
# suppressed (tests/sanitizer/lsan.supp); the environment reaches the tools
# the regression tests start, too.
# They also run several times slower: a longer timeout there.
set(ice_test_environment "")
set(ice_test_timeout 300)
if(ICE_SANITIZE)
  set(ice_test_environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0")
  set(ice_test_timeout 1200)
endif()

# ice_test_dir(<folder> <executable> <libraries...>)
function(ice_test_dir dir name)
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(srcs)
    add_executable(${name} ${srcs})
    target_link_libraries(${name} PRIVATE ice_test_main ${ARGN})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libice/src)
    catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT ${ice_test_timeout} ENVIRONMENT "${ice_test_environment}")
  endif()
endfunction()

file(GLOB unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(d ${unit_dirs})
  if(IS_DIRECTORY ${d})
    get_filename_component(m ${d} NAME)
    # A module's unit tests link only that module (and what it needs), so
    # building them does not compile the rest of the library.
    if(m STREQUAL "render")
      ice_test_dir(${d} test_${m} icerender_lib)
    elseif(m MATCHES "^(util|geometry|mesh)$")
      ice_test_dir(${d} test_${m} ice_${m} CGAL::CGAL)
    else()
      ice_test_dir(${d} test_${m} ice icerender_lib CGAL::CGAL)
    endif()
  endif()
endforeach()
ice_test_dir(${CMAKE_CURRENT_SOURCE_DIR}/verification test_verification ice)
ice_test_dir(${CMAKE_CURRENT_SOURCE_DIR}/regression test_regression ice icerender_lib)

# The ensemble on a real Slurm: the script starts its own munged, slurmctld
# and slurmd, and fails (never skips) where they cannot run. Its two runs
# take two cores.
math(EXPR ice_slurm_wait "${ice_test_timeout} / 2")
add_test(NAME "slurm: make validation SCHEDULER=slurm, an array of two runs, one requeued mid-run, the report after them"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/slurm_array_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/bin
          ${ice_slurm_wait})
set_tests_properties("slurm: make validation SCHEDULER=slurm, an array of two runs, one requeued mid-run, the report after them"
  PROPERTIES TIMEOUT ${ice_test_timeout} PROCESSORS 2 ENVIRONMENT "${ice_test_environment}")

if(ICE_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
    foreach(b ${bench_srcs})
      get_filename_component(n ${b} NAME_WE)
      add_executable(${n} ${b})
      target_link_libraries(${n} PRIVATE ice icerender_lib benchmark::benchmark)
      target_include_directories(${n} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libice/src)
      set_target_properties(${n} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
    endforeach()
  endif()
endif()
