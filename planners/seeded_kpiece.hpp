#pragma once
// The grids of KPIECE-family planners seeded per plan. OMPL 1.5's Discretization (the grid of
// a KPIECE tree) picks the cell and the motion to extend with a generator of its own, which no
// API seeds: it takes the next seed of OMPL's process-wide sequence, so a plan depended on how
// many OMPL generators the process had made before it (LBKPIECE1 gave another plan from the same
// seed in about one process in four). The generator is private; an explicit instantiation may
// name a private member ([temp.spec.general]/6), which is how MemberOf below reaches it.
#include <ompl/config.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>

#include <cstdint>

// The layout this reaches into is OMPL 1.5's; another OMPL must be checked before it builds
// (tests: SeededKpiece.ReachesTheGridGeneratorOfThisOmpl).
static_assert(OMPL_MAJOR_VERSION == 1 && OMPL_MINOR_VERSION == 5,
              "planners/seeded_kpiece.hpp reaches OMPL 1.5's private Discretization::rng_: check it against this OMPL");

namespace fb::kpiece {

/// Tag::type is a pointer to a member; MemberOf<Tag, &C::m> makes get(Tag) return it.
template <class Tag, typename Tag::type Member>
struct MemberOf {
  friend typename Tag::type get(Tag) { return Member; }
};

/// The planner P with its protected Motion type named, so that the grid type can be spelled.
template <class P>
struct Open : P {
  using Grid = ompl::geometric::Discretization<typename P::Motion>;
};

/// Tags naming each planner's grid generator (one per planner: the grids' types differ).
#define FB_GRID_RNG_TAG(TAG, PLANNER)                                                   \
  struct TAG {                                                                          \
    using Planner = ompl::geometric::PLANNER;                                           \
    using type = ompl::RNG Open<Planner>::Grid::*;                                      \
    friend type get(TAG);                                                               \
  };                                                                                    \
  template struct MemberOf<TAG, &Open<ompl::geometric::PLANNER>::Grid::rng_>;
FB_GRID_RNG_TAG(Kpiece1Rng, KPIECE1)
FB_GRID_RNG_TAG(Bkpiece1Rng, BKPIECE1)
FB_GRID_RNG_TAG(Lbkpiece1Rng, LBKPIECE1)
#undef FB_GRID_RNG_TAG

/// Seeds a grid's generator; `salt` tells a planner's grids apart.
template <class Tag>
void seedGrid(typename Open<typename Tag::Planner>::Grid& grid, uint32_t seed, uint32_t salt) {
  (grid.*get(Tag{})).setLocalSeed(seed ^ (0x9e3779b9u * salt));
}

/// Base (KPIECE1 with its own generator seeded, as the planner registry's Seeded<P>) with its
/// grid seeded from the same seed.
template <class Base>
class WithSeededGrid : public Base {
 public:
  WithSeededGrid(const ompl::base::SpaceInformationPtr& si, uint32_t seed) : Base(si, seed) {
    seedGrid<Kpiece1Rng>(this->disc_, seed, 1);
  }
};

/// The same for the bidirectional ones (Tag: Bkpiece1Rng or Lbkpiece1Rng): a grid per tree.
template <class Base, class Tag>
class WithSeededGrids : public Base {
 public:
  WithSeededGrids(const ompl::base::SpaceInformationPtr& si, uint32_t seed) : Base(si, seed) {
    seedGrid<Tag>(this->dStart_, seed, 1);
    seedGrid<Tag>(this->dGoal_, seed, 2);
  }
};

}  // namespace fb::kpiece
