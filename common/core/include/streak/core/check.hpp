// SPDX-License-Identifier: Apache-2.0
// STREAK_CHECK: an always-on check for broken invariants (shapes, indices). It aborts with the
// condition and a message: such a failure is a bug, never bad input (bad input gets an Error).
#pragma once

#include <cstdio>
#include <cstdlib>

#define STREAK_CHECK(cond, msg)                                                               \
  do {                                                                                        \
    if (!(cond)) {                                                                            \
      std::fprintf(stderr, "%s:%d: check failed: %s (%s)\n", __FILE__, __LINE__, #cond, msg); \
      std::abort();                                                                           \
    }                                                                                         \
  } while (0)
