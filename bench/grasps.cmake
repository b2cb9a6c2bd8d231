# Grasp generation by simulated finger closing : candidates per second per core, the
# database written with 1 and 2 jobs (grasps/s, bytes per grasp, force-closure share).
wg_bench(grasps_bench SOURCES grasps_bench.cc LIBS wg_sim wg_grasp)
