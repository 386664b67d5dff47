# Physics shared by the slip plugins (the Abramowitz functions, the exact
# Fukui-Kaneko flow rate and its table, the closed-form laws). A static library so
# that each plugin carries its own copy (plugins stay self-contained shared
# libraries) and the slip tests can check the numerics below the plugin interface.
add_library(hdisim_slip_common STATIC
  src/abramowitz.cpp
  src/fk_exact.cpp
  src/fk_table.cpp)
target_include_directories(hdisim_slip_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hdisim_slip_common PUBLIC hdisim::sdk)
target_compile_features(hdisim_slip_common PUBLIC cxx_std_20)
# Linked into hidden-visibility plugins: keep its symbols out of their export tables.
set_target_properties(hdisim_slip_common PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  POSITION_INDEPENDENT_CODE ON)
