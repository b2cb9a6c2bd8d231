# Charts as PNG with PLplot's cairo driver; no MuJoCo.
wg_module(plot
  SOURCES figure.cc
  DEPS wg_core PkgConfig::PLPLOT)
