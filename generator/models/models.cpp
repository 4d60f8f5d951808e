#include "models/models.hpp"

#include "models/benchmark_parameters.hpp"
#include "tyre/tyre_parameters.hpp"

namespace bikegen::models {

const std::vector<CatalogueEntry>& catalogue() {
  static const std::vector<CatalogueEntry> entries{
      {"wheel_vcx", make_wheel_vcx},
      {"wheel_vax", make_wheel_vax},
      {"wheel_relax", make_wheel_relax},
      {"whipple", make_whipple},
      {"bicycle_relax", make_bicycle_relax},
  };
  return entries;
}

const std::vector<ParameterTable>& parameter_tables() {
  static const std::vector<ParameterTable> tables{benchmark::table(), tyre::data::table()};
  return tables;
}

}  // namespace bikegen::models
