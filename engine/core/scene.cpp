#include "engine/core/scene.hpp"

#include "engine/core/errors.hpp"

namespace mdsph {

std::uint32_t Scene::group_bit(const std::string& name) {
  if (name == "all") throw ConfigError("group name 'all' is reserved (it means every particle)");
  for (std::size_t k = 0; k < group_names.size(); ++k)
    if (group_names[k] == name) return 1u << k;
  if (group_names.size() >= 32) throw ConfigError("at most 32 groups can be defined");
  group_names.push_back(name);
  return 1u << (group_names.size() - 1);
}

std::size_t Scene::register_observable(const std::string& name) {
  for (const auto& o : observables)
    if (o.name == name)
      throw ConfigError(
          "the history column '" + name + "' is reported by " +
          (o.source.empty() ? std::string("another engine") : o.source) +
          (setting_up.empty() ? std::string(" and by this engine") : " and by " + setting_up) +
          "; every history column needs a unique name (give the engines different "
          "names, e.g. Probe{name = ...})");
  observables.push_back({name, 0.0, setting_up});
  return observables.size() - 1;
}

std::uint32_t Scene::find_group(const std::string& name) const {
  if (name == "all") return 0;
  for (std::size_t k = 0; k < group_names.size(); ++k)
    if (group_names[k] == name) return 1u << k;
  std::string valid = "all";
  for (const auto& g : group_names) valid += ", " + g;
  throw ConfigError("unknown group '" + name + "'; defined groups: " + valid);
}

std::size_t Scene::group_size(std::uint32_t mask) const {
  if (mask == 0) return particles.size();
  std::size_t n = 0;
  for (std::uint32_t g : particles.group()) n += (g & mask) != 0;
  return n;
}

std::uint32_t Scene::find_nonempty_group(const std::string& name, const std::string& why) const {
  const std::uint32_t mask = find_group(name);
  if (group_size(mask) == 0)
    throw ConfigError("group '" + name + "' is empty (no particle selected at setup): " + why);
  return mask;
}

void Scene::persist(StateIO& io) {
  io.set_context("scene");
  io("step", step);
  io("time", time);
  io.check("dt", dt, "the time step");
  io("box_lo", box.lo);
  io("box_hi", box.hi);
  io.check("box_periodic", box.periodic, "the box periodicity");
  io("position_version", position_version);
  io.check("groups", group_names, "the set of groups");
  std::vector<std::string> names;
  std::vector<double> values;
  for (const auto& o : observables) names.push_back(o.name), values.push_back(o.value);
  io.check("observables", names, "the history columns");
  io("observable_values", values);
  for (std::size_t k = 0; k < observables.size(); ++k) observables[k].value = values[k];
  io.set_context("neighbour list");
  neighbors.persist(io);
  io.set_context("particle store");
  particles.persist(io);
}

}  // namespace mdsph
