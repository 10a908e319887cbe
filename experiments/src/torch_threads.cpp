// The only torch include of the runner: thread settings.
#include <ATen/Parallel.h>

#include "sacher/experiments/runner.h"

namespace sacher::experiments {

void set_torch_threads(int threads) {
  at::set_num_threads(threads);
  at::set_num_interop_threads(1);
}

}  // namespace sacher::experiments
