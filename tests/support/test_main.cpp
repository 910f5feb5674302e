// GoogleTest main of every rockfrac test executable. It fixes the environment the tests
// rely on before anything starts (the first GL context reads LP_NUM_THREADS), so a test
// behaves the same under ctest and when its executable is run by hand. Variables already
// set by the caller win.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdlib>

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "2", 0);               // deterministic llvmpipe thread pool
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);  // no shader cache written to $HOME
  setenv("OMP_WAIT_POLICY", "passive", 0);         // do not spin while llvmpipe renders
  setenv("ROCKFRAC_SOURCE_DIR", ROCKFRAC_SOURCE_DIR, 0);  // scenarios/, tests/golden/
  // One OpenMP thread per test process unless the caller asks for more: ctest runs tests in
  // parallel (-j), and oversubscribed OpenMP barriers are many times slower. Tests of thread
  // invariance set their thread counts themselves.
  if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(1);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
