// The only torch include of the runner: thread settings.
#include <ATen/Parallel.h>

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
}

}  // namespace sacher::experiments
