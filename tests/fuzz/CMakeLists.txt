# libFuzzer harnesses of the input readers and the grasp database's row decoder (configure with
# clang and -DWG_FUZZ=ON; scripts/fuzz.sh does it). The whole build is instrumented with ASan and UBSan; only these targets are built.
foreach(target scenario plan contacts grasp_row)
  wg_require_sources("fuzz_${target}" ${target}_fuzz.cc)
  add_executable(fuzz_${target} ${target}_fuzz.cc)
  target_link_libraries(fuzz_${target} PRIVATE wg_core wg_grasp wg_source_tree)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
