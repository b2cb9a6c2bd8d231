# Charts as PNG with PLplot's cairo driver; no MuJoCo.
wg_module(plot
  SOURCES figure.cc line_chart.cc layout.cc colours.cc tool_force_plot.cc
  DEPS wg_core PkgConfig::PLPLOT)
