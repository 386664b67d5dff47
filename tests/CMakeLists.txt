# One test executable per folder: tests/<system>/*_test.cpp -> hdisim_test_<system>,
# linked to hdisim_<system> when the framework has that system, else to everything.
find_package(GTest REQUIRED)
include(GoogleTest)

# Plugin tests load plugins through the registry and need nothing else.
set(HDISIM_TEST_LIBS_slip hdisim_plugin)
set(HDISIM_TEST_LIBS_suspension hdisim_plugin)
# Tests that load run configs below the layer that assembles its schema link it too.
set(HDISIM_TEST_LIBS_config hdisim_sections)
set(HDISIM_TEST_LIBS_dynamics hdisim_sections)
set(HDISIM_TEST_LIBS_modes hdisim_sections)

file(GLOB HDISIM_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${HDISIM_TEST_DIRS})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(system ${dir} NAME)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  set(target hdisim_test_${system})
  add_executable(${target} ${sources})
  # A folder's files compile as one translation unit: Google Test's and the framework's
  # headers, and their templates, once per folder instead of once per file. Names at
  # file scope must therefore differ within a folder (shared helpers: *_support.hpp).
  if(HDISIM_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  if(DEFINED HDISIM_TEST_LIBS_${system})
    set(libs ${HDISIM_TEST_LIBS_${system}})
  elseif(system STREQUAL core)
    set(libs hdisim_corelib)
  elseif(TARGET hdisim_${system})
    set(libs hdisim_${system})
  else()
    set(libs hdisim_core)
  endif()
  target_link_libraries(${target} PRIVATE ${libs} hdisim_plugin GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    HDISIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HDISIM_BINARY_DIR="${CMAKE_BINARY_DIR}"
    HDISIM_PLUGIN_DIR="${HDISIM_PLUGIN_BUILD_DIR}")
  add_dependencies(${target} hdisim_builtin_plugins)
  # Per-folder extras (the CLI binary, test-only plugins, fixtures): tests/<system>/extra.cmake.
  if(EXISTS ${dir}/extra.cmake)
    include(${dir}/extra.cmake)
  endif()
  gtest_discover_tests(${target} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endforeach()
