wg_bench(sim_bench SOURCES sim_bench.cc LIBS wg_render wg_sim)
