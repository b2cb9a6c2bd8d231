wg_test(variants_test SOURCES variants_test.cc LIBS wg_variants wg_core LABELS variants_tool)
