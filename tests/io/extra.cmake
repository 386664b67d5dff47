# The plot tests feed plot.py the spectra.csv a dynamic run writes (signal system).
target_link_libraries(${target} PRIVATE hdisim_signal)

# What the figures show (units on the axes, log axes, the contact zoom): plot.py's
# figure functions return the Figure, which this Python test reads (Debian's python3
# with matplotlib, as hdisim runs it).
add_test(NAME PlotUnits.FiguresShowReadableUnitsAndTheContactPatch
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/plot_units_test.py ${CMAKE_SOURCE_DIR}/tools)
