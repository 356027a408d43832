#include "csv_rows.hpp"

#include <algorithm>
#include <fstream>

#include "tp/diagnostics.hpp"

namespace tp::perception {

CsvRow::CsvRow(std::string_view text, std::size_t columns) {
  for (std::size_t start = 0, comma = 0; comma != std::string_view::npos; start = comma + 1) {
    comma = text.find(',', start);
    cells_.push_back(text.substr(start, comma - start));
  }
  if (cells_.size() != columns)
    fail("expected " + std::to_string(columns) + " columns, found " +
         std::to_string(cells_.size()));
}

std::size_t readCsv(const std::filesystem::path& file, const std::string& header,
                    const std::function<void(const CsvRow&)>& row) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open file");
  std::string line;
  if (!std::getline(in, line) || line != header)
    throw InputError(SourceMark{file.string(), 1}.str() + ": expected the header '" + header + "'");
  const std::size_t columns = std::size_t(std::count(header.begin(), header.end(), ',')) + 1;
  std::size_t rows = 0;
  for (int n = 2; std::getline(in, line); ++n, ++rows) {
    try {
      row(CsvRow(line, columns));
    } catch (const std::exception& e) {
      throw InputError(SourceMark{file.string(), n}.str() + ": " + e.what());
    }
  }
  if (in.bad()) throw InputError(file.string() + ": read error");
  return rows;
}

}  // namespace tp::perception
