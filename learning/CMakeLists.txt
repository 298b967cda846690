# The source version (git commit) that train_leader records in settings.yaml, refreshed on every build.
set(FB_SOURCE_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/source_version.cpp)
add_custom_target(fb_source_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${FB_SOURCE_VERSION_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/source_version.cmake
  BYPRODUCTS ${FB_SOURCE_VERSION_CPP}
  COMMENT "source version")
add_library(fb_learning
  ${FB_SOURCE_VERSION_CPP}
  q_network.cpp
  replay.cpp
  dqn_agent.cpp
  native_update.cpp
  gemm.cpp
  update_kernels.cpp
  diagnostics.cpp
  n_step.cpp
  model_file.cpp
  checkpoint_io.cpp
  curriculum.cpp
  trainer.cpp
  throughput.cpp
  training_run.cpp
  dqn_controller.cpp
  dense_kernel.cpp
  greedy_network.cpp
  runtime.cpp)
add_dependencies(fb_learning fb_source_version)
# sqrt without errno (the only effect of the flag): GCC then vectorises Adam's square roots, which
# it must otherwise call one by one in case one sets errno.
set_source_files_properties(update_kernels.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_include_directories(fb_learning PUBLIC ${PROJECT_SOURCE_DIR})
# CBLAS for the native update's matrix products: libblas.so.3, which Debian's alternatives point
# at OpenBLAS (libopenblas0-pthread), the library LibTorch's own products go to.
find_library(FB_CBLAS NAMES blas REQUIRED)
# oneDNN (libdnnl-dev), the other library of those products (train_leader --gemm onednn); it
# brings its own OpenMP runtime (libgomp, LibTorch's too), which runtime.cpp finds at run time.
find_library(FB_DNNL NAMES dnnl REQUIRED)
target_link_libraries(fb_learning PUBLIC fb_world ${TORCH_LIBRARIES} Threads::Threads
                      PRIVATE ${FB_CBLAS} ${FB_DNNL} fb_warnings)
