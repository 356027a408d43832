#pragma once

// The plugin ABI version. A plugin records the value it was compiled with; the registry refuses
// a plugin whose value differs, before it touches any of the plugin's C++ objects. Bump it on
// every change to a header a plugin compiles against (the four interfaces, ParamSchema,
// TerrainMap, the contexts).
#ifndef TP_PLUGIN_INTERFACE_VERSION
#define TP_PLUGIN_INTERFACE_VERSION 4
#endif

namespace tp {
inline constexpr int kInterfaceVersion = 4;
}  // namespace tp
