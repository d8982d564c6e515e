// `helixscan scenes [SCENE] [--json]`: the built-in scenes, one line each; with a scene name or
// file, that scene's surfaces (which also checks a scene file before simulating it).

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "cli/verbs.hpp"
#include "device/drivers/catalog.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/truth.hpp"

namespace helix::cli {

namespace {

int list_scenes(bool json) {
  const auto scenes = drivers::scenes();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : scenes) out.push_back({{"name", s.name}, {"description", s.description}});
    print_json(out);
    return 0;
  }
  std::size_t width = 0;
  for (const auto& s : scenes) width = std::max(width, s.name.size());
  for (const auto& s : scenes) fmt::print("{:<{}}  {}\n", s.name, width, s.description);
  return 0;
}

int show_scene(const std::string& name_or_path, bool json) {
  const sim::Scene scene = sim::load_scene(name_or_path);
  if (json) {
    nlohmann::json surfaces = nlohmann::json::array();
    for (const auto& s : scene.surfaces) surfaces.push_back(to_json(sim::surface_truth(s)));
    print_json({{"name", scene.name},
                {"description", scene.description},
                {"source", scene.source},
                {"surfaces", surfaces}});
    return 0;
  }
  fmt::print("{}: {}\n", scene.name, scene.description);
  for (const auto& s : scene.surfaces)
    fmt::print("  {:>3}  {:<24} {:<9} {} (reflectivity {}{})\n", s.id, s.name,
               sim::geometry_kind(s.geometry), s.material.name, s.material.reflectivity,
               s.material.specular > 0 ? fmt::format(", specular {}", s.material.specular) : "");
  return 0;
}

}  // namespace

void add_scenes_verb(CLI::App& app, VerbResult& result) {
  auto* cmd =
      app.add_subcommand("scenes", "List the built-in scenes, or show one scene's surfaces");
  auto scene = result.keep(std::make_shared<std::string>());
  auto json = result.keep(std::make_shared<bool>(false));
  cmd->add_option("scene", *scene, "a built-in scene name or a scene file (.json) to show");
  cmd->add_flag("--json", *json, "print JSON instead of text");
  cmd->callback([&result, scene, json] {
    result.exit_code = run_verb(
        "scenes", [&] { return scene->empty() ? list_scenes(*json) : show_scene(*scene, *json); });
  });
}

}  // namespace helix::cli
