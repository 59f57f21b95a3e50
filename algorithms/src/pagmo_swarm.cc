// pagmo's swarm methods: PSO (Poli, Kennedy & Blackwell's variants), its generational form,
// grey wolves (Mirjalili's original GWO) and the artificial bee colony (Karaboga).
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>

#include "pagmo_bridge.h"

namespace trajbench::detail {
namespace {

// pagmo::pso and pagmo::pso_gen take the same parameters. pso moves and evaluates one particle
// at a time (each sees the others' latest bests); pso_gen moves the whole swarm, then evaluates
// it (pagmo's bfe path, which trajbench leaves off: it evaluates in the trial's thread).
struct PsoOptions {
  int population = 20;    // particles: pagmo has no default (20 in its tutorials)
  double omega = 0.7298;  // inertia weight or constriction factor: pagmo's default
  double eta1 = 2.05;     // pull toward the particle's own best: pagmo's default
  double eta2 = 2.05;     // pull toward the neighbourhood's best: pagmo's default
  double max_vel = 0.5;   // velocity cap as a fraction of the box width: pagmo's default
  int variant = 5;        // 1..6 (5: canonical constriction, Clerc & Kennedy): pagmo's default
  int neighb_type = 2;    // topology 1 gbest, 2 lbest, 3 von Neumann, 4 adaptive random
  int neighb_param = 4;   // lbest: neighbours per particle; adaptive: max outdegree

  void Bind(OptionList& list) {
    list.Add("population", &population, "particles", Rule::AtLeast(1));
    list.Add("omega", &omega, "inertia weight (variants 1-4) or constriction (5, 6)",
             Rule::Between(0, 1));
    list.Add("eta1", &eta1, "pull toward the particle's best", Rule::Between(0, 4));
    list.Add("eta2", &eta2, "pull toward the neighbourhood's best", Rule::Between(0, 4));
    list.Add("max_vel", &max_vel, "velocity cap, fraction of the box width",
             Rule::Between(1e-12, 1));
    list.Add("variant", &variant, "pagmo's PSO variant (5: constriction)", Rule::Between(1, 6));
    list.Add("neighb_type", &neighb_type,
             "topology: 1 gbest, 2 lbest, 3 von Neumann, 4 adaptive random", Rule::Between(1, 4));
    list.Add("neighb_param", &neighb_param, "lbest neighbours / adaptive outdegree",
             Rule::AtLeast(1));
  }
};

// pagmo::gwo has no parameter but its population (>= 3: the alpha, beta and delta wolves).
struct GwoOptions {
  int population = 20;  // wolves: pagmo needs >= 3
  void Bind(OptionList& list) { list.Add("population", &population, "wolves", Rule::AtLeast(3)); }
};

// pagmo::bee_colony: each generation sends the employed and the onlooker bees (about two
// evaluations per food source) and scouts for sources not improved in `limit` trials.
struct BeeColonyOptions {
  int population = 20;  // food sources: pagmo needs >= 2
  int limit = 20;       // trials before a source is abandoned: pagmo's default
  void Bind(OptionList& list) {
    list.Add("population", &population, "food sources", Rule::AtLeast(2));
    list.Add("limit", &limit, "trials before a food source is abandoned", Rule::AtLeast(1));
  }
};

template <typename Pso>
auto MakePso(const PsoOptions& o, unsigned generations, unsigned seed) {
  return Pso(generations, o.omega, o.eta1, o.eta2, o.max_vel, static_cast<unsigned>(o.variant),
             static_cast<unsigned>(o.neighb_type), static_cast<unsigned>(o.neighb_param),
             /*memory=*/false, seed);
}

}  // namespace

void RegisterPagmoSwarms(AlgorithmRegistry& registry) {
  AddPagmoPeer<PsoOptions>(registry, "pagmo-pso",
                           "pagmo2 particle swarm, particle by particle (6 variants, 4 topologies)",
                           &MakePso<pagmo::pso>);
  AddPagmoPeer<PsoOptions>(registry, "pagmo-pso_gen",
                           "pagmo2 particle swarm, generational (the whole swarm, then evaluated)",
                           &MakePso<pagmo::pso_gen>);
  AddPagmoPeer<GwoOptions>(registry, "pagmo-gwo", "pagmo2 grey wolf optimiser (Mirjalili 2014)",
                           [](const GwoOptions&, unsigned generations, unsigned seed) {
                             return pagmo::gwo(generations, seed);
                           });
  AddPagmoPeer<BeeColonyOptions>(
      registry, "pagmo-bee_colony", "pagmo2 artificial bee colony (Karaboga)",
      [](const BeeColonyOptions& o, unsigned generations, unsigned seed) {
        return pagmo::bee_colony(generations, static_cast<unsigned>(o.limit), seed);
      });
}

}  // namespace trajbench::detail
