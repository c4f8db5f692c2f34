// The named spellings scene.h has always offered, read from the name tables in enum_names.h.

#include "tumble/enum_names.h"
#include "tumble/scene.h"

namespace tumble {

std::string_view integratorName(AngularIntegrator integrator) { return nameOf(integrator); }
std::optional<AngularIntegrator> integratorFromName(std::string_view name) {
  return enumFromName<AngularIntegrator>(name);
}
std::string_view solverName(ContactSolver solver) { return nameOf(solver); }
std::optional<ContactSolver> solverFromName(std::string_view name) {
  return enumFromName<ContactSolver>(name);
}
std::string_view rotationUpdateName(RotationUpdate update) { return nameOf(update); }
std::optional<RotationUpdate> rotationUpdateFromName(std::string_view name) {
  return enumFromName<RotationUpdate>(name);
}
std::string_view dampingModelName(DampingModel model) { return nameOf(model); }
std::optional<DampingModel> dampingModelFromName(std::string_view name) {
  return enumFromName<DampingModel>(name);
}
std::string_view bodyTypeName(BodyType type) { return nameOf(type); }
std::optional<BodyType> bodyTypeFromName(std::string_view name) {
  return enumFromName<BodyType>(name);
}

}  // namespace tumble
