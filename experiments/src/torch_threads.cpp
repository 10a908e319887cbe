// The only torch include of the runner: thread settings.
#include <ATen/Parallel.h>
#include <dlfcn.h>

#include "sacher/experiments/runner.h"

namespace sacher::experiments {

void set_torch_threads(int threads) {
  at::set_num_threads(threads);
  // The inter-op pool can be sized only once per process, before any parallel work.
  static const bool interop_set = [] {
    at::set_num_interop_threads(1);
    return true;
  }();
  (void)interop_set;
  // OpenBLAS keeps its own pool (2 threads here by default): one trial per core must not
  // oversubscribe the cores. Looked up at run time: the BLAS behind libblas.so.3 may differ.
  using SetThreads = void (*)(int);
  if (auto set_blas = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set_blas(threads);
}

}  // namespace sacher::experiments
