#pragma once

#include <charconv>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace tp::perception {

// One data row of a strict, machine-written CSV file (no quoting): a fixed number of columns,
// numbers parsed exactly (std::from_chars round-trips %.17g). Problems throw
// std::runtime_error, which readCsv() turns into an InputError naming the file and line.
class CsvRow {
 public:
  CsvRow(std::string_view text, std::size_t columns);

  [[noreturn]] static void fail(const std::string& what) { throw std::runtime_error(what); }
  std::string_view text(std::size_t i) const { return cells_[i]; }
  double real(std::size_t i) const { return get<double>(i); }

  // Column i as a number or an integer (an unsigned T rejects a sign), the whole cell parsed.
  template <class T>
  T get(std::size_t i) const {
    const std::string_view c = cells_[i];
    T v{};
    const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
    if (ec != std::errc() || end != c.data() + c.size() || c.empty())
      fail("column " + std::to_string(i + 1) + ": '" + std::string(c) + "' is not " +
           (std::is_floating_point_v<T> ? "a number" : "an integer"));
    return v;
  }

 private:
  std::vector<std::string_view> cells_;
};

// Checks that the first line of `file` is `header`, calls `row` for every further line (its
// column count being the header's) and returns their number. Throws InputError "file:line: ...".
std::size_t readCsv(const std::filesystem::path& file, const std::string& header,
                    const std::function<void(const CsvRow&)>& row);

}  // namespace tp::perception
