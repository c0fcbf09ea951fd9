// SPDX-License-Identifier: Apache-2.0
// Which compiled copy of the model this process runs: the -march level it was built for
// ("x86-64-v4", "x86-64-v3", a build's own STREAK_ARCH such as "native", or "default" for the
// portable copy). With runtime dispatch the dynamic loader chose it (common/model/CMakeLists.txt);
// services and benchmarks log it so a slow run can be told from a slow machine.
#pragma once

#include <string_view>

namespace streak::model {

std::string_view kernel_isa();

}  // namespace streak::model
