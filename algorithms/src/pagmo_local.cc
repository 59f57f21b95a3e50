// pagmo's single-point and memory methods: simulated annealing (Corana et al.'s adaptive
// neighbourhood) and improved harmony search (Mahdavi et al.).
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>

#include "pagmo_bridge.h"

namespace trajbench::detail {
namespace {

// A range option pair, NAME_min and NAME_max ("minimum WHAT", "maximum WHAT"), both under
// `rule`, and the check that the minimum does not exceed the maximum.
void AddMinMax(OptionList& list, const std::string& name, double* min, double* max,
               const std::string& what, const Rule& rule) {
  const std::string min_name = name + "_min", max_name = name + "_max";
  list.Add(min_name, min, "minimum " + what, rule);
  list.Add(max_name, max, fmt::format("maximum {} (>= {})", what, min_name), rule);
  list.AddCheck([=]() -> std::optional<std::string> {
    if (*min <= *max) return std::nullopt;
    return fmt::format("{} = {}: must be <= {} ({})", min_name, *min, max_name, *max);
  });
}

// pagmo::simulated_annealing anneals one individual (the population's best) through a fixed
// schedule of n_T_adj * n_range_adj * bin_size * dimension evaluations per evolve(); trajbench
// calls evolve() again from the best so far until the budget is spent (re-annealing), as an
// island evolving repeatedly does.
struct AnnealingOptions {
  int population = 1;        // individuals; only the best is annealed
  double Ts = 10.0;          // starting temperature: pagmo's default
  double Tf = 0.1;           // final temperature: pagmo's default
  int n_T_adj = 10;          // temperature adjustments per schedule: pagmo's default
  int n_range_adj = 1;       // range adjustments per temperature: pagmo's default
  int bin_size = 20;         // mutations per acceptance-rate estimate: pagmo's default
  double start_range = 1.0;  // initial mutation range, fraction of the box: pagmo's default

  void Bind(OptionList& list) {
    list.Add("population", &population, "individuals (the best is annealed)", Rule::AtLeast(1));
    list.Add("Ts", &Ts, "starting temperature", Rule::Between(1e-300, 1e300));
    list.Add("Tf", &Tf, "final temperature (<= Ts)", Rule::Between(1e-300, 1e300));
    list.Add("n_T_adj", &n_T_adj, "temperature adjustments", Rule::AtLeast(1));
    list.Add("n_range_adj", &n_range_adj, "range adjustments per temperature", Rule::AtLeast(1));
    list.Add("bin_size", &bin_size, "mutations per acceptance-rate estimate", Rule::AtLeast(1));
    list.Add("start_range", &start_range, "initial mutation range, fraction of the box",
             Rule::Between(1e-12, 1));
    list.AddCheck([this]() -> std::optional<std::string> {
      if (Tf > Ts) return fmt::format("Tf = {}: must be <= Ts ({})", Tf, Ts);
      return {};
    });
  }
};

// pagmo::ihs: one new harmony per generation, replacing the worst of the memory when better.
struct HarmonyOptions {
  int population = 20;     // harmony memory size: pagmo has no default
  double phmcr = 0.85;     // probability of choosing from memory: pagmo's default
  double ppar_min = 0.35;  // minimum pitch adjustment rate: pagmo's default
  double ppar_max = 0.99;  // maximum pitch adjustment rate: pagmo's default
  double bw_min = 1e-5;    // minimum bandwidth: pagmo's default
  double bw_max = 1.0;     // maximum bandwidth: pagmo's default

  void Bind(OptionList& list) {
    list.Add("population", &population, "harmony memory size", Rule::AtLeast(1));
    list.Add("phmcr", &phmcr, "probability of choosing from memory", Rule::Between(0, 1));
    AddMinMax(list, "ppar", &ppar_min, &ppar_max, "pitch adjustment rate", Rule::Between(0, 1));
    AddMinMax(list, "bw", &bw_min, &bw_max, "distance bandwidth", Rule::Between(1e-300, 1e300));
  }
};

}  // namespace

void RegisterPagmoLocal(AlgorithmRegistry& registry) {
  AddPagmoPeer<AnnealingOptions>(
      registry, "pagmo-simulated_annealing",
      "pagmo2 simulated annealing (Corana's adaptive steps), re-annealed until the budget",
      [](const AnnealingOptions& o, unsigned /*generations*/, unsigned seed) {
        return pagmo::simulated_annealing(o.Ts, o.Tf, static_cast<unsigned>(o.n_T_adj),
                                          static_cast<unsigned>(o.n_range_adj),
                                          static_cast<unsigned>(o.bin_size), o.start_range, seed);
      },
      PagmoPacing{.repeat = true});
  AddPagmoPeer<HarmonyOptions>(
      registry, "pagmo-ihs", "pagmo2 improved harmony search (one new harmony per generation)",
      [](const HarmonyOptions& o, unsigned generations, unsigned seed) {
        return pagmo::ihs(generations, o.phmcr, o.ppar_min, o.ppar_max, o.bw_min, o.bw_max, seed);
      });
}

}  // namespace trajbench::detail
