#include "Kernel/ForceEngine.h"

#include "Kernel/ContactForceEngine.h"

namespace dpm {

namespace {
// Refuses a model named on the command line that does not exist or does not go with the normal
// law, even when the species do not use its slot.
template <class N>
void checkNamedModels(const ContactLawChoice& choice) {
  ContactLawChoice named = choice;
  named.usesSliding = choice.tangential != "auto";
  named.usesRolling = choice.rolling != "auto";
  named.usesCohesion = choice.cohesion != "auto";
  withContactLawOf<N>(named, [](auto) {});
}
}  // namespace

std::unique_ptr<ForceEngine> makeForceEngine(const ContactLawChoice& choice, std::size_t walls,
                                             DashpotVelocity dashpots) {
  std::unique_ptr<ForceEngine> engine;
  const bool known = NormalModels::pick(choice.normal, [&](auto normal) {
    using N = decltype(normal);
    checkNamedModels<N>(choice);
    withContactLawOf<N>(choice, [&](auto law) {
      engine = std::make_unique<ContactForceEngine<decltype(law)>>(walls, choice.rangeSprings, dashpots);
    });
  });
  if (!known)
    throw std::invalid_argument("option --normal: '" + choice.normal + "' is not a model; allowed: " +
                                NormalModels::names());
  if (!engine)  // a slot the species use has no model that goes with this normal law
    throw std::invalid_argument("option --normal: no tangential, rolling or cohesion model goes with '" +
                                choice.normal + "' for what the species use");
  return engine;
}

}  // namespace dpm
