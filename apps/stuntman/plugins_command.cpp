// `stuntman plugins`: every plugin library found, its types and parameters, and every refusal.
#include "cli.hpp"

#include "stuntman/scene.hpp"

#include <cstdio>

namespace stuntman::cli {

int pluginsCommand(const Args& args) {
  Registry registry;
  std::string scene;
  if (option(args, "--scene", scene)) loadScenePlugins(registry, scene);
  else registry.loadFolders(defaultPluginFolders());

  std::printf("plugin folders searched:\n");
  for (const auto& f : registry.searchedFolders()) std::printf("  %s\n", f.c_str());
  int failures = 0;
  for (const auto& lib : registry.libraries()) {
    const StuntmanPluginInfo& info = lib->info();
    std::printf("\n%s %s  (%s)\n", info.pluginName, info.pluginVersion ? info.pluginVersion : "?", lib->path().c_str());
    for (const auto* t : registry.all()) {
      if (t->library != lib) continue;
      // Probe: create and destroy once, so a type whose create fails is reported here, not mid-scene.
      std::string probe = "ok";
      try {
        registry.create(t->kind, t->name);
      } catch (const Error& e) {
        probe = std::string("REFUSED: ") + e.what();
        ++failures;
      }
      std::printf("  %-9s %-24s %s%s\n", kindName(t->kind), t->name.c_str(), t->summary.c_str(),
                  probe == "ok" ? "" : ("\n            " + probe).c_str());
      for (const auto& p : t->params) {
        std::string range;
        if (p.minValue <= p.maxValue) range = " [" + std::to_string(p.minValue) + ", " + std::to_string(p.maxValue) + "]";
        std::printf("            %-22s %-16s default %-12s %-8s%s  %s\n", p.name, paramTypeName(p.type),
                    p.defaultValue ? p.defaultValue : "(required)", p.units ? p.units : "", range.c_str(),
                    p.help ? p.help : "");
      }
    }
  }
  if (!registry.refusals().empty()) {
    std::printf("\nrefused libraries:\n");
    for (const auto& r : registry.refusals()) std::printf("  %s\n      %s\n", r.path.c_str(), r.reason.c_str());
  }
  std::printf("\n%zu libraries loaded, %zu types, %zu libraries refused, %d types failed to create\n",
              registry.libraries().size(), registry.all().size(), registry.refusals().size(), failures);
  return 0;
}

}  // namespace stuntman::cli
