// Tests that take tens of seconds under ASan + UBSan (whole dynamic runs, Slurm jobs,
// 129^2 modes) run in the Release build only. The sanitizer pass is there to find
// memory errors and undefined behaviour; shorter tests of the same code paths run in
// it, and running the long ones there as well took CI's time near its budget.
#pragma once

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define HDISIM_RELEASE_ONLY() \
  GTEST_SKIP() << "long: runs in the Release build only (too slow under the sanitizers)"
#else
#define HDISIM_RELEASE_ONLY() static_cast<void>(0)
#endif
