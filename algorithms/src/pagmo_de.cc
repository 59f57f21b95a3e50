// pagmo's differential evolution family: DE (Storn & Price), SaDE (self-adaptive, jDE or iDE
// adaptation) and DE 1220 (pagmo's own: SaDE that also adapts the mutation variant).
#include <fmt/ranges.h>

#include <cmath>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/sade.hpp>

#include "pagmo_bridge.h"

namespace trajbench::detail {
namespace {

// The stopping tolerances every member of the family has, with pagmo's meaning.
void AddStopTolerances(OptionList& list, double* ftol, double* xtol) {
  list.Add("ftol", ftol, "stop when the fitness spread is below this (0: never)", Rule::AtLeast(0));
  list.Add("xtol", xtol, "stop when the spread in x is below this (0: never)", Rule::AtLeast(0));
}

// pagmo::de. Variants 1..10 (1 best/1/exp ... 10 rand-to-best/1/bin). pagmo has no default
// population (20 in its tutorials) and needs >= 5.
struct DeOptions {
  int population = 20;  // individuals: pagmo needs >= 5
  double F = 0.8;       // weight of the difference vector: pagmo's default
  double CR = 0.9;      // crossover probability: pagmo's default
  int variant = 2;      // mutation variant 1..10 (2: rand/1/exp): pagmo's default
  double ftol = 1e-6;   // stop when the population's fitness spread is below this
  double xtol = 1e-6;   // stop when the population's spread in x is below this

  void Bind(OptionList& list) {
    list.Add("population", &population, "individuals", Rule::AtLeast(5));
    list.Add("F", &F, "weight of the difference vector", Rule::Between(0, 1));
    list.Add("CR", &CR, "crossover probability", Rule::Between(0, 1));
    list.Add("variant", &variant, "mutation variant (pagmo's numbering, 2: rand/1/exp)",
             Rule::Between(1, 10));
    AddStopTolerances(list, &ftol, &xtol);
  }
};

// pagmo::sade. Variants 1..18; variant_adptv 1 (jDE) or 2 (iDE). Needs a population >= 7.
struct SadeOptions {
  int population = 20;    // individuals: pagmo needs >= 7
  int variant = 2;        // mutation variant 1..18 (2: rand/1/exp): pagmo's default
  int variant_adptv = 1;  // F and CR adaptation: 1 jDE, 2 iDE: pagmo's default
  double ftol = 1e-6;     // pagmo's default
  double xtol = 1e-6;     // pagmo's default

  void Bind(OptionList& list) {
    list.Add("population", &population, "individuals", Rule::AtLeast(7));
    list.Add("variant", &variant, "mutation variant (pagmo's numbering, 2: rand/1/exp)",
             Rule::Between(1, 18));
    list.Add("variant_adptv", &variant_adptv, "F and CR adaptation: 1 jDE, 2 iDE",
             Rule::Between(1, 2));
    AddStopTolerances(list, &ftol, &xtol);
  }
};

// pagmo::de1220: the variants it may adapt among (pagmo's default set), each 1..18.
struct De1220Options {
  int population = 20;  // individuals: pagmo needs >= 7
  std::vector<double> allowed_variants = {2, 3, 7, 10, 13, 14, 15, 16};  // pagmo's default set
  int variant_adptv = 1;  // 1 jDE, 2 iDE: pagmo's default
  double ftol = 1e-6;     // pagmo's default
  double xtol = 1e-6;     // pagmo's default

  void Bind(OptionList& list) {
    list.Add("population", &population, "individuals", Rule::AtLeast(7));
    list.Add("allowed_variants", &allowed_variants,
             "mutation variants (1..18) the run adapts among");
    list.Add("variant_adptv", &variant_adptv, "F and CR adaptation: 1 jDE, 2 iDE",
             Rule::Between(1, 2));
    AddStopTolerances(list, &ftol, &xtol);
    list.AddCheck([this]() -> std::optional<std::string> {
      if (allowed_variants.empty()) return "allowed_variants = []: must hold at least one variant";
      for (const double v : allowed_variants) {
        if (v < 1 || v > 18 || v != std::floor(v)) {
          return fmt::format("allowed_variants = [{}]: each must be an integer in [1, 18]",
                             fmt::join(allowed_variants, ", "));
        }
      }
      return {};
    });
  }
  std::vector<unsigned> Variants() const {
    return std::vector<unsigned>(allowed_variants.begin(), allowed_variants.end());
  }
};

}  // namespace

void RegisterPagmoDifferentialEvolution(AlgorithmRegistry& registry) {
  AddPagmoPeer<DeOptions>(
      registry, "pagmo-de", "pagmo2 differential evolution (Storn & Price), 10 variants",
      [](const DeOptions& o, unsigned generations, unsigned seed) {
        return pagmo::de(generations, o.F, o.CR, static_cast<unsigned>(o.variant), o.ftol, o.xtol,
                         seed);
      });
  AddPagmoPeer<SadeOptions>(
      registry, "pagmo-sade", "pagmo2 self-adaptive differential evolution (jDE / iDE)",
      [](const SadeOptions& o, unsigned generations, unsigned seed) {
        return pagmo::sade(generations, static_cast<unsigned>(o.variant),
                           static_cast<unsigned>(o.variant_adptv), o.ftol, o.xtol,
                           /*memory=*/false, seed);
      });
  AddPagmoPeer<De1220Options>(
      registry, "pagmo-de1220", "pagmo2 DE 1220: self-adaptive DE that also adapts its variant",
      [](const De1220Options& o, unsigned generations, unsigned seed) {
        return pagmo::de1220(generations, o.Variants(), static_cast<unsigned>(o.variant_adptv),
                             o.ftol, o.xtol, /*memory=*/false, seed);
      });
}

}  // namespace trajbench::detail
