wg_test(plot_test SOURCES plot_test.cc layout_test.cc LIBS wg_plot wg_core LABELS plot)
# the line chart gallery is written here, to be looked at
target_compile_definitions(plot_test PRIVATE WG_PLOT_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
