// CSV output of simulation results and tables.
#pragma once

#include <string>
#include <vector>

namespace bikedyn {

// Writes a header line and rows; numbers with 17 significant digits. Throws on I/O errors
// naming the file.
void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns);

// Reads a numeric CSV with a header line (for tests and post-processing).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
  int column(const std::string& name) const;
};
CsvTable read_csv(const std::string& path);

}  // namespace bikedyn
