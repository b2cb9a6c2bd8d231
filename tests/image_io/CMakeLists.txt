wg_test(image_io_test SOURCES png_test.cc LIBS wg_image_io LABELS image_io)
