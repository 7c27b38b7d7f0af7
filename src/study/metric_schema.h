#pragma once
// The keys of a metric in a study file (the optimizer's [[objective]] and [[constraints]],
// the Monte Carlo's [[metrics]]): the metric name, its window and its smoothing, with the
// checks after the table is read. For item structs with members `metric` (MetricSpec),
// `smoothing_given` and `line`. Only registry data files include this header.

#include <string>
#include <vector>

#include "sixdof/core/format_number.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/study/metrics.h"

namespace sixdof::metric_keys {

template <class Item>
InputValue GetMetric(const void* item) {
  return As<Item>(item).metric.name;
}

template <class Item>
std::string SetMetric(void* item, const InputValue& value) {
  std::string expected;
  const std::optional<MetricSpec> parsed = ParseMetricName(std::get<std::string>(value), &expected);
  if (!parsed) return expected;
  MetricSpec& metric = As<Item>(item).metric;
  metric.name = parsed->name;
  metric.signal = parsed->signal;
  metric.reduce = parsed->reduce;
  return "";
}

template <class Item>
InputValue GetSmoothing(const void* item) {
  return std::string(ToString(As<Item>(item).metric.smoothing));
}

template <class Item>
std::string SetSmoothing(void* item, const InputValue& value) {
  const std::string& name = std::get<std::string>(value);
  Item& it = As<Item>(item);
  it.metric.smoothing = name == "softmax" ? PeakSmoothing::kSoftmax
                        : name == "pnorm" ? PeakSmoothing::kPNorm
                                          : PeakSmoothing::kNone;
  it.smoothing_given = true;
  return "";
}

/// The keys of a metric; `smoothing_default` documents the default of `smoothing`.
template <class Item>
std::vector<SchemaKey> MetricKeys(
    std::string_view smoothing_default = "`\"softmax\"` for gradient solvers, else `\"none\"`") {
  return {
      CustomKey("metric", StringRule({}, "a metric name"),
                "a named metric or reduce:signal (see Metrics)", &GetMetric<Item>,
                &SetMetric<Item>)
          .Require(kRequired),
      Key<&Item::metric, &MetricSpec::start_time_s>("start_time_s", "s",
                                                    "window: samples with t >= start_time_s")
          .Check({NotNan()}),
      Key<&Item::metric, &MetricSpec::end_time_s>("end_time_s", "s",
                                                  "window: samples with t <= end_time_s")
          .Check({NotNan()}),
      Key<&Item::metric, &MetricSpec::min_altitude_m>("min_altitude_m", "m",
                                                      "window: samples with h >= min_altitude_m")
          .Check({NotNan()}),
      Key<&Item::metric, &MetricSpec::max_altitude_m>("max_altitude_m", "m",
                                                      "window: samples with h <= max_altitude_m")
          .Check({NotNan()}),
      CustomKey("smoothing", StringRule({"none", "softmax", "pnorm"}),
                "max/min metrics: the smooth form of the peak", &GetSmoothing<Item>,
                &SetSmoothing<Item>)
          .DefaultDoc(smoothing_default),
      Key<&Item::metric, &MetricSpec::smoothing_width>("smoothing_width", "",
                                                       "softmax: relative width c")
          .Check({Finite(), Greater(0.0)}),
      Key<&Item::metric, &MetricSpec::p>("p", "", "pnorm exponent").Check({Finite(), AtLeast(1.0)}),
  };
}

/// The checks of a metric's window and smoothing, after its table is read.
template <class Item>
void FinishMetric(Item& item, ReadScope& scope) {
  item.line = scope.line();
  const MetricSpec& m = item.metric;
  if (m.start_time_s && m.end_time_s && !(*m.start_time_s < *m.end_time_s)) {
    scope.Issue("end_time_s", "a number > start_time_s = " + FormatDouble(*m.start_time_s));
  }
  if (m.name.empty() || !item.smoothing_given) return;
  const bool peak = m.reduce == MetricReduce::kMax || m.reduce == MetricReduce::kMin;
  if (!peak && m.smoothing != PeakSmoothing::kNone) {
    scope.Issue("smoothing", "\"none\": only max and min metrics have a smooth form");
  }
  if (m.reduce == MetricReduce::kMin && m.smoothing == PeakSmoothing::kPNorm) {
    scope.Issue("smoothing", "\"none\" or \"softmax\": pnorm smooths maxima only");
  }
}

}  // namespace sixdof::metric_keys
