// The generated single-wheel models, as a type list for typed tests.
#pragma once

#include "wheel_relax.hpp"
#include "wheel_vax.hpp"
#include "wheel_vcx.hpp"
#include "wheel_vcx_baked.hpp"

#include <gtest/gtest.h>

#include <string>

namespace bikedyn::test {

using AllWheelModels = ::testing::Types<models::WheelVcx, models::WheelVax, models::WheelRelax,
                                        models::WheelVcxBaked>;
// The three slip variants with runtime parameters.
using WheelVariants = ::testing::Types<models::WheelVcx, models::WheelVax, models::WheelRelax>;

// A baked model ignores p: its parameters are the defaults, compiled in.
template <class Model>
bool is_baked() {
  const std::string n = Model::kName;
  return n.size() > 6 && n.compare(n.size() - 6, 6, "_baked") == 0;
}

struct ModelNames {
  template <class Model>
  static std::string GetName(int) {
    return Model::kName;
  }
};

}  // namespace bikedyn::test
