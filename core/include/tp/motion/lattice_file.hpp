#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tp/motion/lattice_primitive.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp {

// `native`: TerrainPlanner's own JSON (exact segments). `smac`: Nav2 Smac Planner's lattice
// primitive JSON (nav2_smac_planner/lattice_primitives/README.md), so that users can bring the
// primitive files they already have and take ours to Smac.
enum class LatticeFileFormat { native, smac };

const char* toString(LatticeFileFormat format);

// What a lattice file holds. Files store forward primitives only: reverse ones are derived
// when a set that reverses loads them (Smac's planner does the same).
struct LatticeFile {
  std::string source;  // the file name, for messages
  LatticeFileFormat format = LatticeFileFormat::native;
  std::string generator;  // native: the primitive set that made it; smac: its motion_model
  double resolution_m = 0.0;
  double turning_radius_m = 0.0;  // as recorded; each primitive is checked on its own
  std::vector<double> heading_angles;
  std::vector<LatticePrimitive> primitives;
  std::vector<std::string> notes;  // what reading skipped, and why
};

// Reads either format, told apart by its content. A Smac file's arcs are rebuilt exactly from
// the lattice end and headings (its poses carry 5 decimals) and checked against its recorded
// radius and lengths; its in-place rotations and sideways slides, which no curvature-bounded
// lattice can drive, are skipped and listed in `notes`. Throws InputError naming the file and,
// for JSON syntax, the line and column, or the field (`primitives[3].dx`).
LatticeFile readLatticeFile(const std::filesystem::path& file);
LatticeFile parseLatticeFile(const std::string& text, const std::string& source);

// The lattice a primitive set gets from a file: headings from the file, reverse twins added
// when the set reverses, every primitive checked (radius, end on the lattice) with errors that
// name the file.
StateLattice latticeFromFile(const LatticeFile& file, double min_turning_radius_m,
                             bool allows_reverse);

// The forward primitives of `lattice` in `format`; `generator` names the primitive set.
// Throws InputError when the format cannot hold a primitive (Smac: one arc at most).
std::string formatLatticeFile(const StateLattice& lattice, const std::string& generator,
                              LatticeFileFormat format);
// Writes atomically: the file appears complete or not at all.
void writeLatticeFile(const StateLattice& lattice, const std::string& generator,
                      const std::filesystem::path& file, LatticeFileFormat format);

}  // namespace tp
