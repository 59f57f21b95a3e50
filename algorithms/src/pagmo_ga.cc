// pagmo's genetic algorithms: the simple GA (sga) and the simple evolutionary algorithm (sea,
// a (N+1)-EA: one mutant of the best per generation replaces the worst when not worse).
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>

#include "pagmo_bridge.h"

namespace trajbench::detail {
namespace {

// pagmo::sga: a generational GA with elitism; every generation evaluates a whole new population.
struct SgaOptions {
  int population = 20;                    // individuals: pagmo needs >= 2 (even for sbx)
  double cr = 0.9;                        // crossover probability: pagmo's default
  double eta_c = 1.0;                     // SBX distribution index: pagmo's default
  double m = 0.02;                        // mutation probability per gene: pagmo's default
  double param_m = 1.0;                   // polynomial: distribution index [1, 100]; else width
  int param_s = 2;                        // tournament size, or the best kept (truncated)
  std::string crossover = "exponential";  // pagmo's default
  std::string mutation = "polynomial";    // pagmo's default
  std::string selection = "tournament";   // pagmo's default

  void Bind(OptionList& list) {
    list.Add("population", &population, "individuals", Rule::AtLeast(2));
    list.Add("cr", &cr, "crossover probability", Rule::Between(0, 1));
    list.Add("eta_c", &eta_c, "SBX distribution index (sbx crossover only)", Rule::Between(1, 100));
    list.Add("m", &m, "mutation probability per gene", Rule::Between(0, 1));
    list.Add("param_m", &param_m,
             "polynomial: distribution index in [1, 100]; gaussian, uniform: width in [0, 1] of "
             "the box",
             Rule::Between(0, 100));
    list.Add("param_s", &param_s, "tournament size, or individuals kept by truncation",
             Rule::AtLeast(1));
    list.Add("crossover", &crossover, "crossover",
             Rule::OneOf({"exponential", "binomial", "single", "sbx"}));
    list.Add("mutation", &mutation, "mutation", Rule::OneOf({"polynomial", "gaussian", "uniform"}));
    list.Add("selection", &selection, "selection", Rule::OneOf({"tournament", "truncated"}));
    list.AddCheck([this]() -> std::optional<std::string> {
      if (mutation == "polynomial" && param_m < 1) {
        return fmt::format("param_m = {}: must be in [1, 100] with polynomial mutation", param_m);
      }
      if (mutation != "polynomial" && param_m > 1) {
        return fmt::format("param_m = {}: must be in [0, 1] with {} mutation", param_m, mutation);
      }
      if (param_s > population) {
        return fmt::format("param_s = {}: must be <= population ({})", param_s, population);
      }
      if (crossover == "sbx" && population % 2 != 0) {
        return fmt::format("population = {}: must be even with sbx crossover", population);
      }
      return {};
    });
  }
};

// pagmo::sea has no parameter but its population.
struct SeaOptions {
  int population = 20;  // individuals: pagmo needs >= 1
  void Bind(OptionList& list) {
    list.Add("population", &population, "individuals", Rule::AtLeast(1));
  }
};

}  // namespace

void RegisterPagmoGenetic(AlgorithmRegistry& registry) {
  AddPagmoPeer<SgaOptions>(
      registry, "pagmo-sga", "pagmo2 simple genetic algorithm (generational, elitist)",
      [](const SgaOptions& o, unsigned generations, unsigned seed) {
        return pagmo::sga(generations, o.cr, o.eta_c, o.m, o.param_m,
                          static_cast<unsigned>(o.param_s), o.crossover, o.mutation, o.selection,
                          seed);
      },
      PagmoPacing{.population_per_generation = true});
  AddPagmoPeer<SeaOptions>(
      registry, "pagmo-sea",
      "pagmo2 simple evolutionary algorithm ((N+1)-EA, one mutant per generation)",
      [](const SeaOptions&, unsigned generations, unsigned seed) {
        return pagmo::sea(generations, seed);
      });
}

}  // namespace trajbench::detail
