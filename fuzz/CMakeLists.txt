# libFuzzer targets (clang only): configure a separate build with
#   CXX=clang++ cmake -S . -B build-fuzz -DFB_FUZZ=ON   (what `make fuzz` does)
# Every library is then compiled with coverage and AddressSanitizer + UBSan.
foreach(t fuzz_map fuzz_model fuzz_checkpoint)
  add_executable(${t} ${t}.cpp)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_map PRIVATE fb_world)
target_link_libraries(fuzz_model PRIVATE fb_learning)
target_link_libraries(fuzz_checkpoint PRIVATE fb_learning)
