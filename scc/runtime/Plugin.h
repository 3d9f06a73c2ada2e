#pragma once
// The entry point of a group plugin: one shared library per group, built by the user (or by
// scc_add_statechart_group), loaded by the runtime with dlopen. In one .cpp of the plugin:
//
//   #include <scc/runtime/Plugin.h>
//   SCC_STATECHART_PLUGIN(registry) {
//     registry.add<MyState>("MyGroup", "MyState");
//   }
#include "scc/runtime/StateRegistry.h"

#define SCC_PLUGIN_ABI_VERSION 2  // bump when StateRegistry or StateClass change layout

#define SCC_STATECHART_PLUGIN(registry)                                            \
  extern "C" __attribute__((visibility("default"))) int scc_plugin_abi_version() { \
    return SCC_PLUGIN_ABI_VERSION;                                                 \
  }                                                                                \
  extern "C" __attribute__((visibility("default"))) void scc_plugin_register(      \
      ::scc::runtime::StateRegistry& registry)
