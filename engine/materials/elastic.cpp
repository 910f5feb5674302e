// Linear elastic material: the hypoelastic plane-stress update of the shared stress-rate
// stage is the whole model, so the strength check and damage stages do nothing.
#include "engine/material.h"

namespace rockfrac {

namespace {

class ElasticMaterial final : public Material {
 public:
  std::string_view name() const override { return "elastic"; }
  void project(const State&, StressSpan, Range) const override {}
  void update(State&, Range) const override {}
};

}  // namespace

std::shared_ptr<const Material> make_elastic_material(const MaterialInputs&) {
  return std::make_shared<ElasticMaterial>();
}

}  // namespace rockfrac
