// OpenVDB volumes (wisp/export.h). The grids are sparse: a voxel is stored
// only where the smoke's kernel reaches (cover), so a frame's file is as large
// as the smoke, not the domain.
#include <mutex>
#include <sstream>

#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>

#include "wisp/export.h"

namespace wisp {

std::string encode_vdb(const VolumeGrid& g, const SceneDef& scene) {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });

  // Index (i, j, k) maps to origin + voxel * (i, j, k): a uniform scale, then a translation.
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(g.voxel);
  xform->postTranslate(openvdb::Vec3d(g.origin.x, g.origin.y, g.origin.z));

  auto density = openvdb::FloatGrid::create(0.0f);
  density->setName("density");
  density->setGridClass(openvdb::GRID_FOG_VOLUME);
  auto temperature = openvdb::FloatGrid::create(scene.ambient.temperature);
  temperature->setName("temperature");
  auto velocity = openvdb::Vec3SGrid::create(openvdb::Vec3s(0, 0, 0));
  velocity->setName("velocity");
  velocity->setVectorType(openvdb::VEC_CONTRAVARIANT_RELATIVE);
  for (openvdb::GridBase* grid : {static_cast<openvdb::GridBase*>(density.get()),
                                  static_cast<openvdb::GridBase*>(temperature.get()),
                                  static_cast<openvdb::GridBase*>(velocity.get())}) {
    grid->setTransform(xform);
    grid->setSaveFloatAsHalf(false);
  }
  density->insertMeta("units", openvdb::StringMetadata("kg/m^3 of visible aerosol"));
  // The particles' units, from the registry: the grids hold their values.
  temperature->insertMeta("units", openvdb::StringMetadata(std::string(attr_unit("temperature"))));
  velocity->insertMeta("units", openvdb::StringMetadata(std::string(attr_unit("vx"))));

  const bool fields = !g.temperature.empty();
  auto d = density->getAccessor();
  auto t = temperature->getAccessor();
  auto v = velocity->getAccessor();
  const float ambient = scene.ambient.temperature;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t n = g.index(i, j, k);
        const openvdb::Coord ijk(i, j, k);
        if (g.density[n] > 0) d.setValue(ijk, g.density[n]);
        if (!fields) continue;
        if (g.temperature[n] != ambient) t.setValue(ijk, g.temperature[n]);
        if (g.vx[n] != 0 || g.vy[n] != 0 || g.vz[n] != 0) v.setValue(ijk, openvdb::Vec3s(g.vx[n], g.vy[n], g.vz[n]));
      }
    }
  }

  openvdb::GridPtrVec grids{density, temperature, velocity};
  std::ostringstream bytes(std::ios::binary);
  openvdb::io::Stream(bytes).write(grids);
  return bytes.str();
}

}  // namespace wisp
