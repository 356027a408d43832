// tplan primitives: write the lattice primitives of a config's primitive set to a file.
#include <iostream>
#include <map>

#include "commands.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/motion/configured_primitive_set.hpp"
#include "tp/motion/lattice_file.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp::cli {

Action addPrimitivesCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("primitives",
                                 "Write the lattice primitives of a config's primitive set (JSON)");
  struct Options {
    std::string config, out;
    LatticeFileFormat format = LatticeFileFormat::native;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("CONFIG", o->config, "Pipeline config (YAML) with a primitives: section")
      ->required();
  cmd->add_option("--out", o->out, "Output file (written atomically)")->required();
  const std::map<std::string, LatticeFileFormat> formats{{"native", LatticeFileFormat::native},
                                                         {"smac", LatticeFileFormat::smac}};
  cmd->add_option("--format", o->format,
                  "native (TerrainPlanner, exact segments) or smac (Nav2 Smac Planner's lattice "
                  "primitive JSON)")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case));
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    const PipelineConfig config = loadConfig(o->config, registry);
    const auto set = makeConfiguredPrimitiveSet(config, registry);
    const StateLattice& lattice = set->lattice();
    writeLatticeFile(lattice, config.primitives->type, o->out, o->format);
    std::size_t forward = 0;
    for (const auto& p : lattice.primitives()) forward += !p.reverse();
    for (const auto& note : lattice.notes()) std::cerr << "note: " << note << "\n";
    std::cout << o->out << ": " << forward << " primitives";
    if (lattice.allowsReverse())
      std::cout << " (the lattice adds " << lattice.primitives().size() - forward
                << " reverse twins when it loads them)";
    std::cout << " over " << lattice.headings().size() << " headings at " << lattice.resolution()
              << " m, R_min " << lattice.minTurningRadius() << " m, " << toString(o->format)
              << " format\n";
    return int(kOk);
  };
}

}  // namespace tp::cli
