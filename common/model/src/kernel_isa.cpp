// SPDX-License-Identifier: Apache-2.0
#include "streak/model/kernel_isa.hpp"

namespace streak::model {

std::string_view kernel_isa() { return STREAK_KERNEL_ISA; }

}  // namespace streak::model
