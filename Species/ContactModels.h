#pragma once
// The run-time choice of a contact law: the models each slot offers (adding a model is its header
// and its name in one of these lists), and the call that instantiates the law a run chose.
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "Species/ContactLaw.h"
#include "Species/HertzViscoelastic.h"
#include "Species/LinearViscoelastic.h"
#include "Species/MindlinSliding.h"
#include "Species/ReversibleAdhesion.h"
#include "Species/RollingConstantTorque.h"
#include "Species/RollingFriction.h"
#include "Species/SimplifiedJkr.h"
#include "Species/SlidingFriction.h"

namespace dpm {

template <class... Models>
struct ModelList {
  static std::vector<std::string> nameList() { return {Models::name...}; }
  // "a|b|c"
  static std::string names() {
    std::string s;
    ((s += (s.empty() ? "" : "|") + std::string(Models::name)), ...);
    return s;
  }
  // Calls f(Model{}) for the model of this name; false when there is none.
  template <class F>
  static bool pick(const std::string& name, F&& f) {
    return ((name == Models::name ? (f(Models{}), true) : false) || ...);
  }
  // Calls f(Model{}) for the first model that may be used with normal law N.
  template <class N, class F>
  static void pickDefault(F&& f) {
    bool done = false;
    ((!done && detail::worksWith<Models, N>() ? (f(Models{}), done = true) : false), ...);
  }
};

using NormalModels = ModelList<LinearViscoelastic, HertzViscoelastic>;
using TangentialModels = ModelList<SlidingFriction, MindlinSliding>;
using RollingModels = ModelList<RollingFriction, RollingConstantTorque>;
using CohesionModels = ModelList<ReversibleAdhesion, SimplifiedJkr>;

// What a run asks for: a model name per slot ("auto" for the tangential, rolling and cohesion
// slots: the first of the list that goes with the normal law), and whether the species use each
// slot at all (friction or cohesion > 0 for some pair); a slot not used gets no model.
struct ContactLawChoice {
  std::string normal = "linear", tangential = "auto", rolling = "auto", cohesion = "auto";
  bool usesSliding = false, usesRolling = false, usesCohesion = false;
  // --adhesion-force-max species: the linear adhesion's f_max one constant per pair of species
  bool adhesionForcePerSpecies = false;
  AdhesionRangeSprings rangeSprings = AdhesionRangeSprings::drop;  // --adhesion-range-springs
};

namespace detail {
template <class List, class Absent, class N, class F>
void pickSlot(bool used, const std::string& name, const char* option, F&& f) {
  if (!used) return f(Absent{});
  if (name == "auto") return List::template pickDefault<N>(f);
  if (!List::pick(name, f))
    throw std::invalid_argument("option --" + std::string(option) + ": '" + name + "' is not a model; allowed: " +
                                List::names());
}
}  // namespace detail

namespace detail {
// Calls f(ContactLaw<N, T, R, C>{}), or throws naming the option of a model that does not go with N.
template <class N, class T, class R, class C, class F>
void compose(F&& f) {
  using Law = ContactLaw<N, T, R, C>;
  if constexpr (Law::valid) {
    f(Law{});
  } else {
    const char* option = !worksWith<T, N>() ? "tangential" : !worksWith<R, N>() ? "rolling" : "cohesion";
    const char* model = !worksWith<T, N>() ? T::name : !worksWith<R, N>() ? R::name : C::name;
    const char* needs = !worksWith<T, N>() ? T::requiresNormal : !worksWith<R, N>() ? R::requiresNormal
                                                                                  : C::requiresNormal;
    throw std::invalid_argument("option --" + std::string(option) + ": the model '" + model + "' needs --normal " +
                                needs + ", this run has --normal " + N::name);
  }
}
}  // namespace detail

// Calls f(ContactLaw<...>{}) for the law of normal model N that `choice` composes; throws
// std::invalid_argument naming the option when a model is unknown or does not go with N.
template <class N, class F>
void withContactLawOf(const ContactLawChoice& choice, F&& f) {
  detail::pickSlot<TangentialModels, NoSliding, N>(choice.usesSliding, choice.tangential, "tangential", [&](auto t) {
    detail::pickSlot<RollingModels, NoRolling, N>(choice.usesRolling, choice.rolling, "rolling", [&](auto r) {
      detail::pickSlot<CohesionModels, NoCohesion, N>(choice.usesCohesion, choice.cohesion, "cohesion", [&](auto c) {
        using T = decltype(t);
        using R = decltype(r);
        using C = decltype(c);
        if constexpr (std::is_same_v<C, ReversibleAdhesion>) {
          if (choice.adhesionForcePerSpecies) return detail::compose<N, T, R, ReversibleAdhesionPerSpecies>(f);
        } else if constexpr (C::present) {
          if (choice.adhesionForcePerSpecies)
            throw std::invalid_argument(std::string("option --adhesion-force-max: species is a rule of the linear "
                                                    "adhesion (--cohesion linear); this run has --cohesion ") +
                                        C::name);
        }
        detail::compose<N, T, R, C>(f);
      });
    });
  });
}

}  // namespace dpm
