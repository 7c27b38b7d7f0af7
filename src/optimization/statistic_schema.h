#pragma once
// The keys of a term's statistic over the robust design's dispersion samples in the
// optimization file ([[objective]] and [[constraints]]: statistic, level, k, statistic_width,
// above, probability), with the checks after the table is read. For item structs with a member
// `statistic` (StatisticSpec). Only optimization_spec.cc includes this header.

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixdof/input/read_context.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/optimization/optimization_spec.h"

namespace sixdof::statistic_keys {

using namespace std::string_view_literals;

constexpr std::array kReduces = {
    std::pair{"nominal"sv, SampleReduce::kNominal}, std::pair{"mean"sv, SampleReduce::kMean},
    std::pair{"mean_std"sv, SampleReduce::kMeanStd}, std::pair{"quantile"sv, SampleReduce::kQuantile},
    std::pair{"cvar"sv, SampleReduce::kCvar},       std::pair{"chance"sv, SampleReduce::kChance},
    std::pair{"max"sv, SampleReduce::kMax}};

/// The keys of a term's statistic over the [dispersion] samples.
template <class Item>
void AddStatisticKeys(std::vector<SchemaKey>& keys) {
  using S = StatisticSpec;
  keys.push_back(EnumKey<&kReduces, &Item::statistic, &S::reduce>(
      "statistic",
      "over the [dispersion] samples: nominal (the undispersed flight), mean, mean_std (mean + k "
      "std), quantile or cvar at level (smooth), chance (constraints: P(metric > above) <= "
      "probability), max (the largest sample, in epigraph form)"));
  keys.push_back(Key<&Item::statistic, &S::level>("level", "", "quantile, cvar: alpha")
                     .Check({Greater(0.0), Less(1.0)})
                     .DefaultDoc("0.95"));
  keys.push_back(Key<&Item::statistic, &S::k>("k", "", "mean_std: mean + k std").Check({Finite()}).DefaultDoc("2"));
  keys.push_back(Key<&Item::statistic, &S::width>("statistic_width", "metric units",
                                                  "quantile, cvar, chance: the logistic smoothing width eps")
                     .Check({Finite(), Greater(0.0)})
                     .DefaultDoc("0.05 x the samples' std at the initial design"));
  keys.push_back(Key<&Item::statistic, &S::above>("above", "metric units", "chance: the limit")
                     .Check({Finite()}));
  keys.push_back(Key<&Item::statistic, &S::probability>("probability", "",
                                                        "chance: the largest allowed P(metric > above)")
                     .Check({Greater(0.0), Less(0.5)})
                     .DefaultDoc("0.05"));
}

/// A statistic's keys that belong to another statistic; the defaults of its own.
inline void CheckStatistic(StatisticSpec& s, ReadScope& scope) {
  const SampleReduce r = s.reduce;
  const auto only = [&](std::string_view key, bool allowed, const char* which) {
    if (scope.Given(key) && !allowed) scope.Issue(key, std::string("no ") + std::string(key) + ": it belongs to statistic = " + which);
  };
  only("level", r == SampleReduce::kQuantile || r == SampleReduce::kCvar, "\"quantile\" or \"cvar\"");
  only("k", r == SampleReduce::kMeanStd, "\"mean_std\"");
  only("statistic_width", s.Smoothed(), "\"quantile\", \"cvar\" or \"chance\"");
  only("above", r == SampleReduce::kChance, "\"chance\"");
  only("probability", r == SampleReduce::kChance, "\"chance\"");
  if (r == SampleReduce::kQuantile || r == SampleReduce::kCvar) s.level = s.level.value_or(0.95);
  if (r == SampleReduce::kMeanStd) s.k = s.k.value_or(2.0);
  if (r == SampleReduce::kChance) s.probability = s.probability.value_or(0.05);
}

}  // namespace sixdof::statistic_keys
