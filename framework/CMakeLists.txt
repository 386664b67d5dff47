# The framework: a folder per system, include/hdisim/<system>/ and src/<system>/,
# each built as its own library hdisim_<system> (dependencies listed below, lowest
# first), plus the `hdisim` executable. hdisim_core links them all.
set(HDISIM_SYSTEMS core plugin geometry reynolds loads steady io signal config assembly dynamics modes sections results cml inspect study design cli)
set(HDISIM_DEPS_core hdisim::sdk Eigen3::Eigen)
set(HDISIM_DEPS_plugin hdisim_corelib Boost::filesystem ${CMAKE_DL_LIBS})
set(HDISIM_DEPS_geometry hdisim_corelib tomlplusplus::tomlplusplus)
set(HDISIM_DEPS_reynolds hdisim_corelib hdisim_geometry Threads::Threads
    ${UMFPACK_LIBRARY} ${AMD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
# The per-face kernels select between precomputed values; without trapping math GCC
# may evaluate both arms and so vectorise them (FP exception flags are never read).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/reynolds/discretisation.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
set(HDISIM_DEPS_loads hdisim_corelib)
set(HDISIM_DEPS_steady hdisim_reynolds hdisim_loads)
set(HDISIM_DEPS_io hdisim_corelib Boost::filesystem nlohmann_json::nlohmann_json hdf5::hdf5)
set(HDISIM_DEPS_signal hdisim_io PkgConfig::FFTW3)
set(HDISIM_DEPS_config hdisim_plugin tomlplusplus::tomlplusplus)
set(HDISIM_DEPS_assembly hdisim_config hdisim_plugin hdisim_geometry hdisim_reynolds hdisim_loads hdisim_steady hdisim_io)
set(HDISIM_DEPS_dynamics hdisim_assembly hdisim_steady hdisim_io hdisim_signal)
set(HDISIM_DEPS_modes hdisim_dynamics hdisim_assembly hdisim_io)
# The run config's schema, from the systems that declare its sections (config links none).
set(HDISIM_DEPS_sections hdisim_config hdisim_geometry hdisim_reynolds hdisim_steady hdisim_io hdisim_dynamics hdisim_modes)
set(HDISIM_DEPS_results hdisim_sections hdisim_assembly hdisim_config hdisim_dynamics hdisim_modes hdisim_steady hdisim_io hdisim_signal)
set(HDISIM_DEPS_cml hdisim_sections hdisim_assembly hdisim_config hdisim_geometry hdisim_plugin hdisim_reynolds tomlplusplus::tomlplusplus)
set(HDISIM_DEPS_inspect hdisim_sections hdisim_loads hdisim_config hdisim_io hdisim_signal)
set(HDISIM_DEPS_study hdisim_sections hdisim_assembly hdisim_config hdisim_dynamics hdisim_io tomlplusplus::tomlplusplus)
set(HDISIM_DEPS_design hdisim_sections hdisim_results hdisim_dynamics hdisim_modes hdisim_study hdisim_assembly hdisim_config hdisim_io NLopt::nlopt tomlplusplus::tomlplusplus)
set(HDISIM_DEPS_cli hdisim_sections hdisim_design hdisim_results hdisim_cml hdisim_inspect hdisim_study hdisim_modes hdisim_dynamics hdisim_assembly hdisim_config hdisim_io hdisim_signal hdisim_steady hdisim_plugin hdisim_geometry)

add_library(hdisim_core INTERFACE)
foreach(system ${HDISIM_SYSTEMS})
  # "core" the system is hdisim_corelib; hdisim_core is the everything-target.
  if(system STREQUAL core)
    set(lib hdisim_corelib)
  else()
    set(lib hdisim_${system})
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${system}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  add_library(${lib} STATIC ${sources})
  # A system's files compile as one translation unit (headers and templates once), so
  # names at file scope differ within a system; not cli's, whose command files are
  # each spec() + run() by the same names.
  if(HDISIM_UNITY_BUILD AND NOT system STREQUAL cli)
    set_target_properties(${lib} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_include_directories(${lib} SYSTEM PUBLIC ${SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(${lib} PUBLIC ${HDISIM_DEPS_${system}})
  target_compile_definitions(${lib} PUBLIC
    HDISIM_PLUGIN_RELDIR="../${HDISIM_PLUGIN_INSTALL_DIR}"
    HDISIM_DATA_RELDIR="../${CMAKE_INSTALL_DATADIR}/hdisim"
    HDISIM_VERSION="${PROJECT_VERSION}"
    HDISIM_SOURCE_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")
  target_link_libraries(hdisim_core INTERFACE ${lib})
endforeach()

if(TARGET hdisim_cli)
  add_executable(hdisim app/main.cpp)
  target_link_libraries(hdisim PRIVATE hdisim_cli)
  # The installed binary finds libhdisim_sdk.so in its own prefix, wherever that is.
  set_target_properties(hdisim PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  # Built-in plugins are loaded at run time, never linked: build them with the CLI.
  add_dependencies(hdisim hdisim_builtin_plugins)
  install(TARGETS hdisim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(FILES ${CMAKE_SOURCE_DIR}/tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hdisim/tools)
install(FILES ${CMAKE_SOURCE_DIR}/tools/study/Snakefile ${CMAKE_SOURCE_DIR}/tools/study/collect.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/hdisim/tools/study)
