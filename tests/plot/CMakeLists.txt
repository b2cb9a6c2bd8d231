wg_test(plot_test SOURCES plot_test.cc LIBS wg_plot wg_core LABELS plot)
