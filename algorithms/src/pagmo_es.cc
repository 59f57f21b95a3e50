// pagmo's evolution strategies: CMA-ES (Hansen) and xNES (Glasmachers et al.).
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/xnes.hpp>

#include "pagmo_bridge.h"

namespace trajbench::detail {
namespace {

// pagmo::cmaes. The population is lambda (pagmo needs >= 5; mu = lambda / 2). pagmo has no
// default population; 20 is what pagmo's tutorials use. force_bounds is always on (trajbench
// never evaluates outside the box; pagmo's default is off). memory is moot: one evolve() per run.
struct CmaesOptions {
  int population = 20;  // lambda (individuals per generation): pagmo needs >= 5
  double cc = -1;       // backward time horizon of the evolution path (-1: pagmo's automatic)
  double cs = -1;       // step-size cumulation (-1: automatic)
  double c1 = -1;       // rank-one update learning rate (-1: automatic)
  double cmu = -1;      // rank-mu update learning rate (-1: automatic)
  double sigma0 = 0.5;  // initial step size, as a fraction of the box: pagmo's default
  double ftol = 1e-6;   // stop when the population's fitness spread is below this: pagmo's default
  double xtol = 1e-6;   // stop when the step in x is below this: pagmo's default

  void Bind(OptionList& list) {
    list.Add("population", &population, "lambda: individuals per generation", Rule::AtLeast(5));
    list.Add("cc", &cc, "evolution path horizon; -1: pagmo's automatic value",
             Rule::Between(-1, 1));
    list.Add("cs", &cs, "step-size cumulation; -1: automatic", Rule::Between(-1, 1));
    list.Add("c1", &c1, "rank-one learning rate; -1: automatic", Rule::Between(-1, 1));
    list.Add("cmu", &cmu, "rank-mu learning rate; -1: automatic", Rule::Between(-1, 1));
    list.Add("sigma0", &sigma0, "initial step size (fraction of the box)", Rule::Between(1e-12, 1));
    list.Add("ftol", &ftol, "stop when the fitness spread is below this (0: never)",
             Rule::AtLeast(0));
    list.Add("xtol", &xtol, "stop when the step in x is below this (0: never)", Rule::AtLeast(0));
    list.AddCheck([this]() -> std::optional<std::string> {
      for (const auto& [option, value] :
           {std::pair{"cc", cc}, {"cs", cs}, {"c1", c1}, {"cmu", cmu}}) {
        if (auto error = AutoOrIn(option, value, 0, 1, false)) return error;
      }
      return {};
    });
  }
};

// pagmo::xnes. pagmo needs a population >= 4.
struct XnesOptions {
  int population = 20;    // lambda: individuals per generation
  double eta_mu = -1;     // learning rate of the mean (-1: pagmo's automatic, 1)
  double eta_sigma = -1;  // learning rate of the step size (-1: automatic)
  double eta_b = -1;      // learning rate of the covariance (-1: automatic)
  double sigma0 = -1;     // initial width as a fraction of the box (-1: automatic, 0.5)
  double ftol = 1e-6;     // pagmo's default
  double xtol = 1e-6;     // pagmo's default

  void Bind(OptionList& list) {
    list.Add("population", &population, "lambda: individuals per generation", Rule::AtLeast(4));
    list.Add("eta_mu", &eta_mu, "mean learning rate; -1: automatic", Rule::Between(-1, 1));
    list.Add("eta_sigma", &eta_sigma, "step-size learning rate; -1: automatic",
             Rule::Between(-1, 1));
    list.Add("eta_b", &eta_b, "covariance learning rate; -1: automatic", Rule::Between(-1, 1));
    list.Add("sigma0", &sigma0, "initial width (fraction of the box); -1: automatic",
             Rule::Between(-1, 1));
    list.Add("ftol", &ftol, "stop when the fitness spread is below this (0: never)",
             Rule::AtLeast(0));
    list.Add("xtol", &xtol, "stop when the step in x is below this (0: never)", Rule::AtLeast(0));
    list.AddCheck([this]() -> std::optional<std::string> {
      for (const auto& [option, value] : {std::pair{"eta_mu", eta_mu},
                                          {"eta_sigma", eta_sigma},
                                          {"eta_b", eta_b},
                                          {"sigma0", sigma0}}) {
        if (auto error = AutoOrIn(option, value, 0, 1, true)) return error;
      }
      return {};
    });
  }
};

}  // namespace

void RegisterPagmoEvolutionStrategies(AlgorithmRegistry& registry) {
  AddPagmoPeer<CmaesOptions>(registry, "pagmo-cmaes",
                             "pagmo2 CMA-ES: covariance matrix adaptation (Hansen), bounds forced",
                             [](const CmaesOptions& o, unsigned generations, unsigned seed) {
                               return pagmo::cmaes(generations, o.cc, o.cs, o.c1, o.cmu, o.sigma0,
                                                   o.ftol, o.xtol,
                                                   /*memory=*/false, /*force_bounds=*/true, seed);
                             });
  AddPagmoPeer<XnesOptions>(
      registry, "pagmo-xnes", "pagmo2 xNES: exponential natural evolution strategy, bounds forced",
      [](const XnesOptions& o, unsigned generations, unsigned seed) {
        return pagmo::xnes(generations, o.eta_mu, o.eta_sigma, o.eta_b, o.sigma0, o.ftol, o.xtol,
                           /*memory=*/false, /*force_bounds=*/true, seed);
      });
}

}  // namespace trajbench::detail
