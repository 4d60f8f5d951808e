#include "bikedyn/io/csv.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace bikedyn {

void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns) {
  if (header.size() != columns.size())
    throw std::logic_error("write_csv: " + std::to_string(header.size()) + " names for " +
                           std::to_string(columns.size()) + " columns");
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::string line;
  for (std::size_t j = 0; j < header.size(); ++j) line += (j ? "," : "") + header[j];
  std::fprintf(f, "%s\n", line.c_str());
  const std::size_t rows = columns.empty() ? 0 : columns[0].size();
  for (std::size_t i = 0; i < rows; ++i) {
    line.clear();
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) line += ',';
      line += i < columns[j].size() ? fmt::format("{:.17g}", columns[j][i]) : std::string();
    }
    std::fprintf(f, "%s\n", line.c_str());
  }
  if (std::fclose(f) != 0) throw std::runtime_error("error writing " + path);
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw std::invalid_argument("CSV has no column '" + name + "'");
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  CsvTable t;
  std::string line;
  int row = 0;
  // Lines starting with '#' before the header are comments.
  do {
    ++row;
    if (!std::getline(in, line)) throw std::runtime_error(path + ": no header line");
  } while (!line.empty() && line[0] == '#');
  {
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) t.header.push_back(cell);
  }
  t.columns.resize(t.header.size());
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::stringstream s(line);
    std::string cell;
    std::size_t j = 0;
    while (std::getline(s, cell, ',')) {
      if (j >= t.columns.size()) throw std::runtime_error(path + ":" + std::to_string(row) + ": too many cells");
      t.columns[j++].push_back(cell.empty() ? std::nan("") : std::stod(cell));
    }
  }
  return t;
}

}  // namespace bikedyn
