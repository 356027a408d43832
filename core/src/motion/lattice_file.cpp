#include "tp/motion/lattice_file.hpp"

#include <fstream>
#include <sstream>

#include "lattice_formats.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/atomic_file.hpp"
#include "tp/motion/lattice_generator.hpp"

namespace tp {

namespace {

using nlohmann::json;

// "line L, column C" of a byte offset, for JSON syntax errors.
std::string lineColumn(const std::string& text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

const char* toString(LatticeFileFormat format) {
  return format == LatticeFileFormat::smac ? "smac" : "native";
}

LatticeFile parseLatticeFile(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message repeats the position as a byte offset; the line and column say more.
    std::string what = e.what();
    if (const auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw InputError(source + ":" + lineColumn(text, e.byte) + ": JSON " + what);
  } catch (const json::exception& e) {
    // Parses but cannot be represented, e.g. a number beyond a double's range (out_of_range).
    throw InputError(source + ": JSON " + e.what());
  }
  if (lattice_formats::isSmac(j)) return lattice_formats::fromSmac(j, source);
  if (lattice_formats::isNative(j)) return lattice_formats::fromNative(j, source);
  throw InputError(source + ": not a lattice file: expected TerrainPlanner's (\"format\": \"" +
                   lattice_formats::kNativeFormatName +
                   "\") or Nav2 Smac's (\"lattice_metadata\") JSON");
}

LatticeFile readLatticeFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file.string() + ": cannot read the lattice file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return parseLatticeFile(text.str(), file.string());
}

StateLattice latticeFromFile(const LatticeFile& file, double min_turning_radius_m,
                             bool allows_reverse) {
  try {
    HeadingSet headings = HeadingSet::fromAngles(file.heading_angles);
    auto all = withReverseTwins(headings, file.primitives, allows_reverse);
    return StateLattice(file.resolution_m, std::move(headings), min_turning_radius_m,
                        allows_reverse, std::move(all), file.notes);
  } catch (const InputError& e) {
    throw InputError(file.source + ": " + e.what());
  }
}

std::string formatLatticeFile(const StateLattice& lattice, const std::string& generator,
                              LatticeFileFormat format) {
  const nlohmann::ordered_json j = format == LatticeFileFormat::smac
                                       ? lattice_formats::toSmac(lattice)
                                       : lattice_formats::toNative(lattice, generator);
  return j.dump(1, '\t') + "\n";
}

void writeLatticeFile(const StateLattice& lattice, const std::string& generator,
                      const std::filesystem::path& file, LatticeFileFormat format) {
  writeFileAtomically(file, formatLatticeFile(lattice, generator, format));
}

}  // namespace tp
