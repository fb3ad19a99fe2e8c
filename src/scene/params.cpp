// Finding tables and rows by name.
#include "wisp/params.h"

#include <vector>
#include <cstring>

namespace wisp::params {

std::span<const Table* const> all_tables() {
  static const std::vector<const Table*> tables = [] {
    std::vector<const Table*> t = {
        &domain_table(),   &ambient_table(),  &solver_table(),   &turbulence_table(), &dfsph_table(),
        &time_step_table(), &composition_table(), &aerosol_table(), &emitter_table(),  &collider_table(),
        &material_table(), &motion_table(),   &output_table(),   &render_table(),     &camera_table(),
        &light_table(),    &sky_table(),      &export_table()};
    for (const ShapeKind& k : emitter_shapes()) t.push_back(k.keys);
    for (const ShapeKind& k : collider_shapes()) t.push_back(k.keys);
    return t;
  }();
  return tables;
}

const Table* find_table(std::string_view name) {
  for (const Table* t : all_tables()) {
    if (t->name == name) return t;
  }
  return nullptr;
}

const Param* find(const Table& t, std::string_view key) {
  for (const Param& p : t.params) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

int choice_index(const Param& p, const void* owner) {
  int v = 0;
  std::memcpy(&v, p.field(const_cast<void*>(owner)), sizeof v);
  return v;
}

void set_choice_index(const Param& p, void* owner, int index) { std::memcpy(p.field(owner), &index, sizeof index); }

}  // namespace wisp::params
