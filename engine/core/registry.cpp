#include "engine/core/registry.hpp"

#include "engine/check/watchdog.hpp"
#include "engine/core/errors.hpp"
#include "engine/coupling/bridge_force.hpp"
#include "engine/drive/box_deform.hpp"
#include "engine/drive/force_reset.hpp"
#include "engine/drive/indenter.hpp"
#include "engine/drive/integrator.hpp"
#include "engine/drive/rigid_driver.hpp"
#include "engine/io/history.hpp"
#include "engine/io/lammps_data_writer.hpp"
#include "engine/io/probe.hpp"
#include "engine/io/vtk_writer.hpp"
#include "engine/io/xyz_writer.hpp"
#include "engine/md/lj_force.hpp"
#include "engine/neighbor/cell_binner.hpp"
#include "engine/sph/sph_density.hpp"
#include "engine/sph/sph_force.hpp"
#include "engine/sph/sph_stress.hpp"
#include "engine/sph/tlsph.hpp"
#include "engine/sph/torque_scaling.hpp"

namespace mdsph {

const Registry& Registry::instance() {
  static const Registry reg = [] {
    Registry r;
    r.add<ForceReset>("ForceReset");
    r.add<CellBinner>("CellBinner");
    r.add<LJForce>("LJForce");
    r.add<SPHDensity>("SPHDensity");
    r.add<SPHStress>("SPHStress");
    r.add<SPHForce>("SPHForce");
    r.add<TLSPH>("TLSPH");
    r.add<TorqueScaling>("TorqueScaling");
    r.add<BridgeForce>("BridgeForce");
    r.add<Indenter>("Indenter");
    r.add<BoxDeform>("BoxDeform");
    r.add<Integrator>("Integrator");
    r.add<RigidDriver>("RigidDriver");
    r.add<VTKWriter>("VTKWriter");
    r.add<XYZWriter>("XYZWriter");
    r.add<History>("History");
    r.add<LAMMPSDataWriter>("LAMMPSDataWriter");
    r.add<Probe>("Probe");
    r.add<Watchdog>("Watchdog");
    return r;
  }();
  return reg;
}

const EngineInfo* Registry::find(std::string_view name) const {
  for (const auto& e : engines_)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto& e : engines_) out.push_back(e.name);
  return out;
}

std::unique_ptr<Engine> Registry::create(const std::string& name,
                                         const std::map<std::string, ParamValue>& given) const {
  const EngineInfo* info = find(name);
  if (!info) {
    std::string valid;
    for (const auto& n : names()) valid += (valid.empty() ? "" : ", ") + n;
    throw ConfigError("unknown engine '" + name + "'; valid engines: " + valid);
  }
  auto engine = info->make(validate_params(info->schema, given, name));
  engine->name_ = info->name;
  return engine;
}

}  // namespace mdsph
