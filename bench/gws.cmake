# GWS construction and task-oriented quality evaluation.
wg_bench(gws_bench SOURCES gws_bench.cc LIBS wg_grasp glpk)
