// The catalogue of models the generator knows. A new model is one new file in this
// folder and one line in models.cpp.
#pragma once

#include "core/model.hpp"
#include "core/parameter_table.hpp"

#include <functional>
#include <string>
#include <vector>

namespace bikegen::models {

struct CatalogueEntry {
  std::string name;
  std::function<ModelDefinition()> make;
};

const std::vector<CatalogueEntry>& catalogue();

// Parameter facts shared by several models and the runtime, emitted as C tables.
const std::vector<ParameterTable>& parameter_tables();

ModelDefinition make_wheel_vcx();
ModelDefinition make_wheel_vax();
ModelDefinition make_wheel_relax();
ModelDefinition make_whipple();
ModelDefinition make_bicycle_relax();

}  // namespace bikegen::models
