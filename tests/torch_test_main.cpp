// GoogleTest main for the suites that use LibTorch: one intra-op thread, as the programs run.
#include <gtest/gtest.h>

#include "learning/runtime.hpp"

int main(int argc, char** argv) {
  fb::configureTorchRuntime();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
