# PNG files of core::Image through libpng (Debian libpng-dev); no MuJoCo, no OpenCV.
wg_module(image_io
  SOURCES png.cc
  DEPS wg_core PNG::PNG)
