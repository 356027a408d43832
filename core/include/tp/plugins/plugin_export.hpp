#pragma once

// Include this in exactly one source file of a plugin library and write, at namespace scope:
//
//   TP_PLUGIN(tp::CostTerm, SlopeCost, "slope", "1.0.0", "slope magnitude cost")
//
// where SlopeCost derives from the interface (first argument) and has a static
// `tp::ParamSchema schema()`. Two symbols are exported through Boost.DLL aliases: the interface
// version as a plain `int()` function, which the host checks before it touches anything else,
// and the descriptor.

#include <boost/dll/alias.hpp>
#include <memory>

#include "tp/interface_version.hpp"
#include "tp/plugins/plugin_descriptor.hpp"

namespace tp::plugin_abi {
// Kept as plain functions: the version must be readable even from a plugin whose C++ layout
// differs from the host's.
using InterfaceVersionFn = int();
using DescriptorFn = const tp::PluginDescriptor&();
inline constexpr const char* kInterfaceVersionSymbol = "tp_plugin_interface_version";
inline constexpr const char* kDescriptorSymbol = "tp_plugin_descriptor";
}  // namespace tp::plugin_abi

#define TP_PLUGIN(Interface, Class, TypeName, Version, Summary)                                  \
  namespace tp_plugin_exports {                                                                  \
  static int interfaceVersion() { return TP_PLUGIN_INTERFACE_VERSION; }                          \
  static const ::tp::PluginDescriptor& descriptor() {                                            \
    static const ::tp::PluginDescriptor d{                                                       \
        TypeName,                                                                                \
        Version,                                                                                 \
        TP_PLUGIN_INTERFACE_VERSION,                                                             \
        Summary,                                                                                 \
        Class::schema(),                                                                         \
        ::tp::PluginFactory<Interface>([] { return std::unique_ptr<Interface>(new Class()); })}; \
    return d;                                                                                    \
  }                                                                                              \
  }                                                                                              \
  BOOST_DLL_ALIAS(tp_plugin_exports::interfaceVersion, tp_plugin_interface_version)              \
  BOOST_DLL_ALIAS(tp_plugin_exports::descriptor, tp_plugin_descriptor)
